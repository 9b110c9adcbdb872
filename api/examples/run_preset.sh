#!/usr/bin/env bash
# Runs a preset through the API: fetch it, POST it to /simulations, print
# each law's tip errors. Needs curl and python3 (for reading JSON only).
#   FLEXTUNE_URL=http://127.0.0.1:8080/api/v1 api/examples/run_preset.sh [PRESET]
set -euo pipefail
api="${FLEXTUNE_URL:-http://127.0.0.1:8080/api/v1}"
preset="${1:-paper-table4}"

# --fail-with-body: an error status fails the script and shows the problem+json.
curl --silent --show-error --fail-with-body "$api/presets/$preset" |
  curl --silent --show-error --fail-with-body -X POST -H 'Content-Type: application/json' \
    --data-binary @- "$api/simulations?points=0" |
  python3 -c '
import json, sys
result = json.load(sys.stdin)
print("%s: move of %.4f s" % (result["scenario"], result["move_duration_s"]))
for law in result["laws"]:
    m = law["metrics"]
    print("  %-12s %-8s max|ex| %.4g mm  max|ey| %.4g mm"
          % (law["label"], law["status"], m["max_abs_ex_m"] * 1e3, m["max_abs_ey_m"] * 1e3))
'
