#!/usr/bin/env bash
# Long fuzzing runs: each harness of tests/fuzz for 10^7 executions (FUZZ_RUNS to change it), after building them as
# .ci/fuzz does. Prints, per harness, the executions, the rate and
# the crashes found (0 or 1: a run stops at its first finding, whose input is left in build-fuzz/findings-long/<name>/).
# Figures only: it never fails on a finding.
# The scenario harness runs with -max_len=4096: its two largest seeds (whole scenario files, 8-16 kB) make every
# mutation parse and check the full Gunnerus system and cut the rate about fivefold; the small seeds that extend
# those files reach the same loader code (crane_extends.json, crane_case2_small.json, extends.json).
# Usage: bench/fuzz_long.sh [NAME...]
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
runs="${FUZZ_RUNS:-10000000}"
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(protocol scenario sweep operation numeric_table directional_spectrum model_description system_structure)
FUZZ_SECONDS=0 .ci/fuzz >/dev/null 2>&1 || true  # builds only
dir=build-fuzz
[ -x "$dir/tests/fuzz/protocol_fuzz" ] || { echo "the harnesses did not build; run .ci/fuzz to see why" >&2; exit 1; }
printf '%-14s %12s %10s %8s %10s\n' harness executions exec/s crashes seconds
for name in "${names[@]}"; do
  work="$dir/corpus/$name"
  findings="$dir/findings-long/$name"
  mkdir -p "$work" "$findings"
  rm -f "$findings"/crash-* "$findings"/leak-* "$findings"/timeout-* "$findings"/oom-*
  max_len=()
  [ "$name" != scenario ] || max_len=(-max_len=4096)
  start=$(date +%s)
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$dir/tests/fuzz/${name}_fuzz" -runs="$runs" "${max_len[@]}" -rss_limit_mb=2048 -timeout=25 \
    -artifact_prefix="$findings/" -print_final_stats=1 "$work" "tests/fuzz/corpus/$name" >"$findings/log.txt" 2>&1
  seconds=$(( $(date +%s) - start ))
  execs=$(grep -oE "stat::number_of_executed_units: *[0-9]+" "$findings/log.txt" | awk '{print $2}' | tail -1)
  [ -n "$execs" ] || execs=$(grep -oE "#[0-9]+" "$findings/log.txt" | tail -1 | tr -d '#')
  crashes=$(find "$findings" -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' | wc -l)
  rate=$(grep -oE "stat::average_exec_per_sec: *[0-9]+" "$findings/log.txt" | awk '{print $2}' | tail -1)
  printf '%-14s %12s %10s %8s %10s\n' "$name" "${execs:-0}" "${rate:-?}" "$crashes" "$seconds"
done
