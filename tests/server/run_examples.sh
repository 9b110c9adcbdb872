#!/usr/bin/env bash
# Starts `flextune serve` on a free 127.0.0.1 port with a scratch data folder,
# runs every script of api/examples against it, and stops it. Each example is
# bounded by `timeout`; the server is stopped on any exit.
#   tests/server/run_examples.sh FLEXTUNE_BINARY EXAMPLES_DIR
set -euo pipefail
binary="$1"
examples="$2"
source "$(dirname "${BASH_SOURCE[0]}")/../../scripts/lib/scratch_server.sh"
start_scratch_server "$binary" --threads 2 --quiet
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
