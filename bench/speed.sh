#!/usr/bin/env bash
# Issue 12's speed figures (figures only, never pass/fail): the unpaced real-time factor of `marops run` for
#   - scenarios/gunnerus_crane.json            the crane on the DP vessel, one wave system (100 components)
#   - scenarios/examples/two_seas.json         the same with two spread wave systems (skipped while absent)
#   - scenarios/gunnerus_dp.json               the vessel and DP chain without the crane
# each RUNS times: the wall-clock factor as the run reports it (simulated over wall time of the stepping) and the
# CPU-time factor (simulated time over the process's user + system time, setup included), min and median; the CVODE
# steps and error-test failures per macro step of each continuous component; then one more run with --profile for the
# wall time by component. On a shared machine the CPU-time factor is the steadier of the two; neither is an assertion.
# Usage: bench/speed.sh [-n RUNS] [-d DURATION_S] MAROPS
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck source=bench/run_options.sh
. "$here/bench/run_options.sh"
read_run_options "$@"
shift "$options_used"
[ $# -eq 1 ] || { echo "usage: $0 [-n RUNS] [-d DURATION_S] MAROPS" >&2; exit 2; }
marops="$1"
[ -x "$marops" ] || { echo "$0: $marops is not an executable" >&2; exit 2; }
time_cmd=/usr/bin/time
[ -x "$time_cmd" ] || { echo "$0: needs $time_cmd (Debian package time) for the CPU time" >&2; exit 2; }
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

bench_one() {
  local label="$1" scenario="$2"
  if [ ! -f "$scenario" ]; then
    echo "== $label: skipped, $(realpath --relative-to="$here" "$scenario" 2>/dev/null || echo "$scenario") is not there"
    return
  fi
  local log="$out/$(basename "$scenario").log"
  : >"$log"
  for ((r = 0; r < runs; ++r)); do
    "$time_cmd" -f "cpu_seconds %U %S" "$marops" run "$scenario" --duration "$duration" --out "$out/run" >>"$log" 2>&1
  done
  echo "== $label: $(basename "$scenario") --duration $duration ($runs runs, $("$marops" --version 2>/dev/null | head -1))"
  awk -v duration="$duration" '
    function median(a, n,    i, j, t) {
      for (i = 2; i <= n; ++i) for (j = i; j > 1 && a[j - 1] > a[j]; --j) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t }
      return (n % 2) ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
    }
    /simulated time/ { macro = $5; sub(/\(/, "", macro) }
    /real-time factor/ { f[++n] = $3 + 0 }
    /^cpu_seconds/ { c[++m] = duration / ($2 + $3) }
    /steps=/ {
      name = $1
      for (i = 2; i <= NF; ++i) { split($i, kv, "="); s[name, kv[1]] += kv[2] }
      names[name] = 1; count[name]++
    }
    END {
      printf "  real-time factor, wall  median %.0fx  (min %.0fx)\n", median(f, n), f[1]
      printf "  real-time factor, CPU   median %.0fx  (min %.0fx)\n", median(c, m), c[1]
      for (k in names) {
        q = count[k] * macro
        printf "  %-16s CVODE steps %.3f, rhs %.3f, error-test failures %.4f per macro step\n", k,
               s[k, "steps"] / q, s[k, "rhs_evaluations"] / q, s[k, "error_test_failures"] / q
      }
    }' "$log"
  "$marops" run "$scenario" --duration "$duration" --out "$out/run" --profile | sed -n '/time by component/,$p'
}

bench_one "crane, 1 wave system" "$here/scenarios/gunnerus_crane.json"
bench_one "crane, 2 wave systems" "$here/scenarios/examples/two_seas.json"
bench_one "vessel alone (DP chain, no crane)" "$here/scenarios/gunnerus_dp.json"
