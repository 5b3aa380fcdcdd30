#!/usr/bin/env bash
# Benchmark of the real-time server (figures, never pass/fail):
#   - pacing lateness p50/p99/max of the simulation thread at rtf 1 (0.01 s step) over PACING_S seconds,
#   - set-point round-trip latency p50/p99/max (console: set-point sent -> first telemetry frame showing it) with
#     1, 10 and 50 clients (the console plus 0, 9, 49 observers subscribed at the full step rate),
#   - telemetry throughput received by the observers,
#   - server CPU (utime + stime over wall time) and memory (VmRSS, VmHWM),
#   - at the end, the contended inbox drains and dropped frames of the whole run (bench/bench_pacing.sh: lateness under load).
# Usage: bench/bench_server.sh [BUILD_DIR] (default build); env PACING_S (default 60), SCENARIO, PORT.
set -euo pipefail
default_port=18080
# shellcheck source=bench/server_common.sh
. "$(dirname "$0")/server_common.sh"
pacing_s="${PACING_S:-60}"
profile="$here/scenarios/consoles/slew_and_extend.json"
runs="$(mktemp -d)"
url="ws://127.0.0.1:$port/ws"

trap 'stop_server; rm -rf "$runs"' EXIT
start_server "$runs/serve.log" "$scenario" --runs "$runs"

echo "server: $(head -c 300 "$runs/serve.log" | head -1)"
echo "scenario: $scenario"

echo "== pacing at rtf 1 over $pacing_s s (no clients; the pacer keeps the last 8192 steps for p50/p99) =="
c0=$(server_cpu_ticks); t0=$(date +%s.%N)
sleep "$pacing_s"
c1=$(server_cpu_ticks); t1=$(date +%s.%N)
server_health; echo
echo "server CPU idle-paced: $(echo "($c1 - $c0) / $server_ticks / ($t1 - $t0) * 100" | bc -l | xargs printf '%.1f') % of one core"
grep -E 'VmRSS|VmHWM' "/proc/$server_pid/status" | tr -s ' ' | tr '\n' ' '; echo
for clients in 1 10 50; do
  echo "== set-point round trip with $clients client(s) =="
  c0=$(server_cpu_ticks); t0=$(date +%s.%N)
  "$marops" console --url "$url" --profile "$profile" --observers $((clients - 1)) \
    --observe 'crane.craneSetPoint1[*]' 'crane.winchSetPoint' 'crane.slewAngle' 'crane.state[*]' 'vesselModel.cgShipMotion.*' 2>/dev/null
  c1=$(server_cpu_ticks); t1=$(date +%s.%N)
  echo "server CPU during the run: $(echo "($c1 - $c0) / $server_ticks / ($t1 - $t0) * 100" | bc -l | xargs printf '%.1f') % of one core"
  grep -E 'VmRSS|VmHWM' "/proc/$server_pid/status" | tr -s ' ' | tr '\n' ' '; echo
done

echo "== after the client runs: pacing (frames dropped, step boundaries whose drain met a push: docs/pacing.md) =="
server_health | jq -c '{lateness_s, overruns, paced_steps, pacing}'
