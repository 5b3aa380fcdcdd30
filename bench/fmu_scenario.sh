#!/usr/bin/env bash
# The cost of exported FMUs in a whole scenario (figures only, never pass/fail): scenarios/gunnerus_dp.json run
# unpaced (`marops run --duration DURATION_S`) natively and with one instance (-i NAME, default the vessel
# vesselModel) or all of them (-a) replaced by their exported FMUs (`marops export-fmu --scenario ... --instance NAME`),
# imported in process, and with -p also isolated (`"isolation": "process"`, a host process per FMU). The variants run
# interleaved, run by run, RUNS times; for each it prints the real-time factor (simulated over the wall time of the
# stepping, as `marops run` reports it) and the CPU-time factor (simulated time over the user + system time of marops
# and its host processes, setup included), median and min, and whether its results.csv is byte-identical to the native
# run's (it should be, in process and isolated: docs/fmi.md, "Exporting").
# Usage: bench/fmu_scenario.sh [-n RUNS] [-d DURATION_S] [-i NAME | -a] [-p] MAROPS
#   -n runs (default 5); -d simulated seconds (default 600, the scenario's own; more than 50, where its events are);
#   -i NAME: the instance replaced (default vesselModel); -a: every instance; -p: adds the isolated variant.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
usage="usage: $0 [-n RUNS] [-d DURATION_S] [-i NAME | -a] [-p] MAROPS"
runs=5 duration=600 instance=vesselModel all=OFF isolated=0
while getopts "n:d:i:ap" opt; do
  case "$opt" in
    n) runs="$OPTARG" ;;
    d) duration="$OPTARG" ;;
    i) instance="$OPTARG" ;;
    a) all=ON ;;
    p) isolated=1 ;;
    *) echo "$usage" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { echo "$usage" >&2; exit 2; }
marops="$(realpath "$1")"
[ -x "$marops" ] || { echo "$0: $1 is not an executable" >&2; exit 2; }
time_cmd=/usr/bin/time
[ -x "$time_cmd" ] || { echo "$0: needs $time_cmd (Debian package time) for the CPU time" >&2; exit 2; }
scenario="$here/scenarios/gunnerus_dp.json"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
export XDG_CACHE_HOME="$out/cache"  # the FMUs are unpacked there, not into the user's cache

# The FMUs: every instance with -a (the target gunnerus_fmus's script), else the one.
only="$instance"
if [ "$all" = ON ]; then
  what="all instances" only=""
  cmake -DMAROPS_BIN="$marops" -DSCENARIO="$scenario" -DOUT_DIR="$out/fmus" \
    -P "$here/server/fmus/export_scenario_fmus.cmake" >"$out/export.log" 2>&1 || { cat "$out/export.log" >&2; exit 1; }
else
  what="$instance"
  mkdir -p "$out/fmus"
  "$marops" export-fmu --scenario "$scenario" --instance "$instance" --out "$out/fmus/$instance.fmu" >"$out/export.log"
fi

# The copies sit in a folder of links to the scenario folder's entries, so that their relative paths (parameter
# sets, data files) resolve as the original's do.
mkdir -p "$out/scenario"
for entry in "$(dirname "$scenario")"/*; do ln -s "$entry" "$out/scenario/"; done
variants=(native in_process)
[ "$isolated" -eq 1 ] && variants+=(process)
declare -A file=([native]="$scenario")
for v in "${variants[@]:1}"; do
  file[$v]="$out/scenario/fmu_bench_$v.json"
  cmake -DSCENARIO="$scenario" -DOUT="${file[$v]}" -DFMU_DIR="$out/fmus" -DINSTANCES="$only" -DALL="$all" \
    -DISOLATION="$v" -P "$here/bench/fmu_scenario_copy.cmake"
  "$marops" inspect "${file[$v]}" >/dev/null  # unpacks the FMUs into the cache before the timed runs
done

for ((r = 0; r < runs; ++r)); do
  for v in "${variants[@]}"; do
    "$time_cmd" -f "cpu_seconds %U %S" "$marops" run "${file[$v]}" --duration "$duration" --out "$out/run_$v" \
      >>"$out/$v.log" 2>&1 || { tail -5 "$out/$v.log" >&2; exit 1; }
  done
done

echo "== $(basename "$scenario") --duration $duration, $runs runs, FMUs for $what ($("$marops" --version | head -1))"
declare -A label=([native]="native" [in_process]="FMUs in process" [process]="FMUs isolated")
for v in "${variants[@]}"; do
  if [ "$v" = native ]; then
    same="(the reference)"
  elif cmp -s "$out/run_native/results.csv" "$out/run_$v/results.csv"; then
    same="results.csv byte-identical to native"
  else
    same="results.csv DIFFERS from native: $(cmp "$out/run_native/results.csv" "$out/run_$v/results.csv" | head -1)"
  fi
  awk -v duration="$duration" -v label="${label[$v]}" -v same="$same" '
    function median(a, n,    i, j, t) {
      for (i = 2; i <= n; ++i) for (j = i; j > 1 && a[j - 1] > a[j]; --j) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t }
      return (n % 2) ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
    }
    /real-time factor/ { f[++n] = $3 + 0 }
    /^cpu_seconds/ { c[++m] = duration / ($2 + $3) }
    END {
      printf "  %-16s real-time factor median %7.1fx (min %7.1fx)   CPU-time factor median %7.1fx   %s\n",
             label, median(f, n), f[1], median(c, m), same
    }' "$out/$v.log"
done
