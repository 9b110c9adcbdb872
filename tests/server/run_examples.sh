#!/usr/bin/env bash
# Starts `flextune serve` on a free 127.0.0.1 port with a scratch data folder,
# runs every script of api/examples against it, and stops it. Each example is
# bounded by `timeout`; the server is stopped on any exit.
#   tests/server/run_examples.sh FLEXTUNE_BINARY EXAMPLES_DIR
set -euo pipefail
binary="$1"
examples="$2"
scratch="$(mktemp -d)"
server_pid=""
cleanup() {
  if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$scratch"
}
trap cleanup EXIT

"$binary" serve --port 0 --threads 2 --quiet --data-dir "$scratch/data" >"$scratch/stdout" 2>"$scratch/stderr" &
server_pid=$!
for _ in $(seq 100); do
  grep -q '^FlexTune serving ' "$scratch/stdout" && break
  sleep 0.05
done
address="$(sed -n 's|^FlexTune serving \(http://127\.0\.0\.1:[0-9]*/\)$|\1|p' "$scratch/stdout")"
if [ -z "$address" ]; then
  echo "run_examples: the server did not start" >&2
  cat "$scratch/stderr" >&2
  exit 1
fi
export FLEXTUNE_URL="${address}api/v1"
echo "run_examples: server at $FLEXTUNE_URL"

passed=0
failed=0
run() {
  echo "--- $*"
  if timeout 60 "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $*"; fi
}
run "$examples/run_preset.sh" paper-table4
run "$examples/sweep_damping_error.sh"
run "$examples/analyze_first_screen.sh" paper-claim
run "$examples/export_comparison.sh" "$scratch/exports-sh"
run python3 "$examples/flextune_client.py" "$scratch/exports-py"
# The exports exist and are what they claim to be.
run python3 -c 'import json, sys; b = json.load(open(sys.argv[1])); assert b["kind"] == "flextune-comparison-bundle"' \
  "$scratch/exports-sh/flextune-comparison.json"
run grep -q '^scenario,label,law,status' "$scratch/exports-py/comparison.csv"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
