#!/usr/bin/env bash
# Benchmark of the real-time server (figures, never pass/fail):
#   - pacing lateness p50/p99/max of the simulation thread at rtf 1 (0.01 s step) over PACING_S seconds,
#   - set-point round-trip latency p50/p99/max (console: set-point sent -> first telemetry frame showing it) with
#     1, 10 and 50 clients (the console plus 0, 9, 49 observers subscribed at the full step rate),
#   - telemetry throughput received by the observers,
#   - server CPU (utime + stime over wall time) and memory (VmRSS, VmHWM),
#   - at the end, the contended inbox drains and dropped frames of the whole run (bench/bench_pacing.sh: lateness under load).
# Usage: bench/bench_server.sh [BUILD_DIR] (default build-server); env PACING_S (default 60), SCENARIO, PORT.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build-server}"
marops="$build/server/marops"
pacing_s="${PACING_S:-60}"
port="${PORT:-18080}"
scenario="${SCENARIO:-$here/scenarios/gunnerus_crane.json}"
profile="$here/scenarios/consoles/slew_and_extend.json"
runs="$(mktemp -d)"
url="ws://127.0.0.1:$port/ws"

"$marops" serve "$scenario" --port "$port" --runs "$runs" --web /nonexistent 2>"$runs/serve.log" &
pid=$!
trap 'kill -TERM $pid 2>/dev/null || true; wait $pid 2>/dev/null || true; rm -rf "$runs"' EXIT
for _ in $(seq 100); do curl -sf "http://127.0.0.1:$port/healthz" >/dev/null && break; sleep 0.1; done

ticks=$(getconf CLK_TCK)
cpu_ticks() { awk '{print $14 + $15}' "/proc/$pid/stat"; }
echo "server: $(head -c 300 "$runs/serve.log" | head -1)"
echo "scenario: $scenario"

echo "== pacing at rtf 1 over $pacing_s s (no clients; the pacer keeps the last 8192 steps for p50/p99) =="
c0=$(cpu_ticks); t0=$(date +%s.%N)
sleep "$pacing_s"
c1=$(cpu_ticks); t1=$(date +%s.%N)
curl -s "http://127.0.0.1:$port/healthz"; echo
echo "server CPU idle-paced: $(echo "($c1 - $c0) / $ticks / ($t1 - $t0) * 100" | bc -l | xargs printf '%.1f') % of one core"
grep -E 'VmRSS|VmHWM' "/proc/$pid/status" | tr -s ' ' | tr '\n' ' '; echo
for clients in 1 10 50; do
  echo "== set-point round trip with $clients client(s) =="
  c0=$(cpu_ticks); t0=$(date +%s.%N)
  "$marops" console --url "$url" --profile "$profile" --observers $((clients - 1)) \
    --observe 'crane.craneSetPoint1[*]' 'crane.winchSetPoint' 'crane.slewAngle' 'crane.state[*]' 'vesselModel.cgShipMotion.*' 2>/dev/null
  c1=$(cpu_ticks); t1=$(date +%s.%N)
  echo "server CPU during the run: $(echo "($c1 - $c0) / $ticks / ($t1 - $t0) * 100" | bc -l | xargs printf '%.1f') % of one core"
  grep -E 'VmRSS|VmHWM' "/proc/$pid/status" | tr -s ' ' | tr '\n' ' '; echo
done

echo "== after the client runs: pacing (frames dropped, step boundaries whose drain met a push: docs/pacing.md) =="
curl -s "http://127.0.0.1:$port/healthz" | jq -c '{lateness_s, overruns, paced_steps, pacing}'
