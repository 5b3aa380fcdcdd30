#!/usr/bin/env bash
# Unpaced real-time factor of `marops run` (figures, never pass/fail): each scenario RUNS times, the binaries
# interleaved run by run (A B A B ...) so that a comparison holds on a shared, noisy machine; prints the min and
# median real-time factor (simulated over wall time, as `marops run` reports it) and the CVODE steps and error-test
# failures per macro step of every continuous component (from the run's solver statistics).
# Usage: bench/run_factor.sh [-n RUNS] [-d DURATION_S] MAROPS [MAROPS_B ...] [-- SCENARIO ...]
#   default scenarios: scenarios/gunnerus_crane.json and scenarios/gunnerus_dp.json (the vessel without the crane).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck source=bench/run_options.sh
. "$here/bench/run_options.sh"
read_run_options "$@"
shift "$options_used"
binaries=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do binaries+=("$1"); shift; done
[ $# -gt 0 ] && shift
scenarios=("$@")
[ ${#scenarios[@]} -eq 0 ] && scenarios=("$here/scenarios/gunnerus_crane.json" "$here/scenarios/gunnerus_dp.json")
[ ${#binaries[@]} -eq 0 ] && { echo "usage: $0 [-n RUNS] [-d DURATION_S] MAROPS [MAROPS_B ...] [-- SCENARIO ...]" >&2; exit 2; }
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

for scenario in "${scenarios[@]}"; do
  for ((r = 0; r < runs; ++r)); do
    for b in "${!binaries[@]}"; do
      "${binaries[$b]}" run "$scenario" --duration "$duration" --out "$out/run" >>"$out/$b.$(basename "$scenario")" 2>&1
    done
  done
  for b in "${!binaries[@]}"; do
    echo "== ${binaries[$b]} $(basename "$scenario") --duration $duration ($runs runs)"
    awk -v runs="$runs" '
      /simulated time/ { macro = $5; sub(/\(/, "", macro) }
      /real-time factor/ { f[++n] = $3 + 0 }
      /steps=/ {
        name = $1
        for (i = 2; i <= NF; ++i) { split($i, kv, "="); s[name, kv[1]] += kv[2] }
        names[name] = 1; count[name]++
      }
      END {
        for (i = 2; i <= n; ++i) for (j = i; j > 1 && f[j - 1] > f[j]; --j) { t = f[j]; f[j] = f[j - 1]; f[j - 1] = t }
        med = (n % 2) ? f[(n + 1) / 2] : (f[n / 2] + f[n / 2 + 1]) / 2
        printf "  real-time factor  min %.1fx  median %.1fx  max %.1fx\n", f[1], med, f[n]
        for (c in names) {
          k = count[c] * macro
          printf "  %-16s CVODE steps %.3f, rhs %.3f, error-test failures %.4f per macro step\n", c,
                 s[c, "steps"] / k, s[c, "rhs_evaluations"] / k, s[c, "error_test_failures"] / k
        }
      }' "$out/$b.$(basename "$scenario")"
  done
done
