# Sourced, not run: starts `flextune serve` on a free 127.0.0.1 port with a
# scratch data folder, and stops it (and removes the folder) when the
# sourcing script exits. Shared by the benchmarks and tests that talk to a
# real server (bench/http_benchmark.sh, bench/convergence_check_cost.sh,
# tests/server/run_examples.sh).
#   start_scratch_server BINARY [SERVE_OPTIONS...]
# Sets: scratch (the folder; the server's stdout and stderr are there),
# server_pid, address ("http://127.0.0.1:PORT/"). Fails, with the server's
# stderr, when it does not say "FlexTune serving" within 5 s.

scratch="$(mktemp -d)"
server_pid=""
stop_scratch_server() {
  if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$scratch"
}
trap stop_scratch_server EXIT

start_scratch_server() {
  local binary="$1"
  shift
  "$binary" serve --port 0 "$@" --data-dir "$scratch/data" >"$scratch/stdout" 2>"$scratch/stderr" &
  server_pid=$!
  for _ in $(seq 100); do
    grep -q '^FlexTune serving ' "$scratch/stdout" && break
    sleep 0.05
  done
  address="$(sed -n 's|^FlexTune serving \(http://127\.0\.0\.1:[0-9]*/\)$|\1|p' "$scratch/stdout")"
  if [ -z "$address" ]; then
    echo "the server did not start:" >&2
    cat "$scratch/stderr" >&2
    return 1
  fi
}
