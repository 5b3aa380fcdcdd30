#!/usr/bin/env bash
# Pacing lateness of `marops serve` (figures, never pass/fail), idle and under a synthetic load, for each pacing
# configuration:
#   normal    default scheduling, sleep only
#   spin      default scheduling, --spin-us SPIN_US
#   rt        --rt-priority RT_PRIORITY (SCHED_FIFO where the process may; the log line says what was granted)
#   rt+spin   both
# The load: LOAD busy-loop shell processes (default: one per core, so every core is busy), at normal priority, for
# the whole measurement; they are stopped afterwards. No client is connected (the server steps, records and
# publishes its frames to nobody).
# For each run it prints: paced steps, lateness p50 and p99 (the worst of the /healthz samples taken every
# SAMPLE_S seconds: the pacer's percentiles cover its last 8192 steps, 82 s at 0.01 s), max, overruns (steps later
# than 1 ms) over the run, the server's CPU (utime + stime over wall time, % of one core) and the time spent spinning.
# First, unless PROBE_S=0, the platform's floor: a SCHED_FIFO busy loop (python3, under chrt; nothing in the system
# at normal priority can take its CPU) reads the monotonic clock for PROBE_S seconds and prints the gaps it saw. Gaps
# there are time the CPU itself was away (a virtual machine's vCPU descheduled by its host, firmware interrupts): no
# pacing option can get below them.
# Usage: bench/bench_pacing.sh [BUILD_DIR]
#   env DURATION_S (per run, default 60), CONDITIONS ("idle load"), CONFIGS ("normal spin rt rt+spin"), LOAD (nproc),
#       SPIN_US (100), RT_PRIORITY (10), SAMPLE_S (40), SCENARIO (scenarios/gunnerus_crane.json), PORT (18090),
#       PROBE_S (10), RECORD (1: the server writes its run record, results.csv every step, as by default; 0: --runs '', no record).
set -euo pipefail
default_port=18090
# shellcheck source=bench/server_common.sh
. "$(dirname "$0")/server_common.sh"
duration="${DURATION_S:-60}"
conditions="${CONDITIONS:-idle load}"
configs="${CONFIGS:-normal spin rt rt+spin}"
load_n="${LOAD:-$(nproc)}"
spin_us="${SPIN_US:-100}"
rt_priority="${RT_PRIORITY:-10}"
sample_s="${SAMPLE_S:-40}"
record="${RECORD:-1}"
work="$(mktemp -d)"
load_pids=()

stop_load() {
  for p in "${load_pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${load_pids[@]}"; do wait "$p" 2>/dev/null || true; done
  load_pids=()
}
trap 'stop_server; stop_load; rm -rf "$work"' EXIT

start_load() {
  for _ in $(seq "$load_n"); do
    bash -c 'while :; do :; done' &
    load_pids+=($!)
  done
}

field() { jq -r "($1) // 0" <<<"$2"; }

echo "marops: $marops"
echo "scenario: $scenario; $duration s per run; load: $load_n busy loops on $(nproc) cores; spin $spin_us us;" \
     "rt priority $rt_priority; run record: $([ "$record" = 0 ] && echo off || echo on)"
echo "machine: $(uptime)"
probe_s="${PROBE_S:-10}"
if [ "$probe_s" != 0 ]; then
  echo "platform floor ($probe_s s of a SCHED_FIFO $rt_priority busy loop reading the monotonic clock):"
  chrt -f "$rt_priority" python3 -c '
import sys, time
end = time.monotonic() + float(sys.argv[1]); last = time.monotonic(); gaps = []
while last < end:
    t = time.monotonic()
    if t - last > 0.0005: gaps.append(t - last)
    last = t
print("    gaps over 0.5 ms: %d, over 1 ms: %d, max %.1f ms" % (len(gaps), sum(g > 1e-3 for g in gaps), 1e3 * max(gaps, default=0)))
' "$probe_s" || echo "    (chrt -f refused: no real-time privilege here)"
fi
printf '%-9s %-8s %7s %9s %9s %9s %6s %7s %7s %s\n' condition config steps p50_ms p99_ms max_ms over1ms cpu_% spin_s \
       scheduling
for condition in $conditions; do
  for config in $configs; do
    flags=()
    case "$config" in
      normal) ;;
      spin) flags+=(--spin-us "$spin_us") ;;
      rt) flags+=(--rt-priority "$rt_priority") ;;
      rt+spin) flags+=(--rt-priority "$rt_priority" --spin-us "$spin_us") ;;
      *) echo "unknown config $config" >&2; exit 2 ;;
    esac
    [ "$condition" = load ] && start_load
    mkdir -p "$work/runs"
    runs_dir="$work/runs"
    [ "$record" = 0 ] && runs_dir=""
    start_server "$work/serve.log" "$scenario" --runs "$runs_dir" "${flags[@]}"
    c0=$(server_cpu_ticks); t0=$(date +%s.%N)
    worst_p99=0; worst_p50=0; left="$duration"
    while [ "$(echo "$left > 0" | bc)" = 1 ]; do
      chunk=$(echo "if ($left < $sample_s) $left else $sample_s" | bc)
      sleep "$chunk"
      left=$(echo "$left - $chunk" | bc)
      h=$(server_health)
      worst_p99=$(echo "$(field .lateness_s.p99 "$h")" "$worst_p99" | awk '{print ($1 > $2) ? $1 : $2}')
      worst_p50=$(echo "$(field .lateness_s.p50 "$h")" "$worst_p50" | awk '{print ($1 > $2) ? $1 : $2}')
    done
    c1=$(server_cpu_ticks); t1=$(date +%s.%N)
    h=$(server_health)
    # The threads' scheduling classes (TS: normal, FF: SCHED_FIFO) and real-time priorities.
    sched=$(ps -L -o comm=,cls=,rtprio= -p "$server_pid" | awk '$1 ~ /marops-/ {printf "%s:%s/%s ", $1, $2, $3}')
    cpu=$(echo "($c1 - $c0) / $server_ticks / ($t1 - $t0) * 100" | bc -l)
    ms() { awk -v x="$1" 'BEGIN { printf "%.3f", x * 1000 }'; }
    printf '%-9s %-8s %7d %9s %9s %9s %6d %7.1f %7.3f %s\n' "$condition" "$config" "$(field .paced_steps "$h")" \
      "$(ms "$worst_p50")" "$(ms "$worst_p99")" "$(ms "$(field .lateness_s.max "$h")")" "$(field .overruns "$h")" "$cpu" \
      "$(field .pacing.spin_s "$h")" "$sched"
    grep -h "SCHED_FIFO\|real-time" "$work/serve.log" | sed 's/^/    /' || true
    stop_server
    stop_load
    rm -rf "$work/runs"
  done
done
