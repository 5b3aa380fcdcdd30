# Sourced by the server benchmarks (bench_server.sh, bench_pacing.sh): starting `marops serve` in the background,
# waiting for its /healthz, stopping it, and reading its CPU time. Source it as `. "$(dirname "$0")/server_common.sh"`
# (the script's first argument is then read as its BUILD_DIR). It sets
#   here      the source folder
#   marops    BUILD_DIR/server/marops (BUILD_DIR: the first argument, default build)
#   scenario  $SCENARIO, default scenarios/gunnerus_crane.json
#   port      $PORT, default $default_port (set it before sourcing; 18080 otherwise)
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
marops="${1:-$here/build}/server/marops"
scenario="${SCENARIO:-$here/scenarios/gunnerus_crane.json}"
port="${PORT:-${default_port:-18080}}"
server_pid=""
server_ticks=$(getconf CLK_TCK)

# start_server LOG SERVE_ARGS...: `marops serve SERVE_ARGS... --port $port --web /nonexistent` (no panel) with stderr
# to LOG; returns once /healthz answers (at most 20 s).
start_server() {
  local log="$1"
  shift
  "$marops" serve "$@" --port "$port" --web /nonexistent 2>"$log" &
  server_pid=$!
  for _ in $(seq 200); do server_health >/dev/null && return 0; sleep 0.1; done
  echo "marops serve did not answer on port $port; its log:" >&2
  cat "$log" >&2
  return 1
}

server_health() { curl -sf "http://127.0.0.1:$port/healthz"; }

stop_server() {
  if [ -n "$server_pid" ]; then
    kill -TERM "$server_pid" 2>/dev/null || true
    wait "$server_pid" 2>/dev/null || true
    server_pid=""
  fi
}

# The server's CPU time so far (utime + stime) in clock ticks of $server_ticks per second.
server_cpu_ticks() { awk '{print $14 + $15}' "/proc/$server_pid/stat"; }
