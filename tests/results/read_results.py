"""Reads results.h5 and sweep.h5 of `marops run/sweep --format hdf5` with h5py (docs/results.md), as a second tool
besides the HDF5 C API: prints each recorded variable with its unit and checks them against variables.json.
Usage: read_results.py MAROPS_BIN SOURCE_DIR WORK_DIR. Exits 77 (skipped) when h5py is not installed."""
import json
import os
import subprocess
import sys

try:
    import h5py
except ImportError:
    print("SKIP: python3-h5py is not installed")
    sys.exit(77)

marops, source, work = sys.argv[1:4]
out = os.path.join(work, "h5py_run")
scenario = os.path.join(source, "scenarios", "gunnerus_crane.json")
subprocess.run([marops, "run", scenario, "--duration", "60", "--quiet", "--format", "hdf5", "--out", out,
                "--record", "crane.slewAngle,crane.wireTension,vesselModel.cgShipMotion.angularDisplacement.*"],
               check=True)
units = {c["name"]: c["unit"] for c in json.load(open(os.path.join(out, "variables.json")))["columns"]}
failures = 0
with h5py.File(os.path.join(out, "results.h5"), "r") as f:
    time = f["time"]
    print(f"{f.attrs['scenario']} seed {f.attrs['seed']} marops {f.attrs['marops_version']}: "
          f"{time.shape[0]} rows, time in {time.attrs['unit']} to {time[-1]}")
    for name in f.attrs["columns"]:
        d = f["variables"][name]
        print(f"  {name} [{d.attrs['unit']}] {d.attrs['causality']}: {d.attrs['description']}")
        if d.attrs["unit"] != units[name] or d.shape != time.shape or d.attrs["name"] != name:
            print(f"FAIL: {name}: unit {d.attrs['unit']!r} (variables.json {units[name]!r}), shape {d.shape}")
            failures += 1
sweep_out = os.path.join(work, "h5py_sweep")
sweep = subprocess.run([marops, "sweep", os.path.join(source, "scenarios", "examples", "msd_sweep.json"), "--quiet",
                        "--format", "hdf5", "--out", sweep_out])
with h5py.File(os.path.join(sweep_out, "sweep.h5"), "r") as f:
    mean = f["statistics/msd.x/mean"]
    print(f"sweep: {f.attrs['cases']} cases; msd.x mean [{mean.attrs['unit']}]: {list(mean[:])}")
    if mean.attrs["unit"] != "m" or mean.shape != (6,) or sweep.returncode != 0:
        print("FAIL: sweep.h5")
        failures += 1
sys.exit(1 if failures else 0)
