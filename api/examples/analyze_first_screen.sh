#!/usr/bin/env bash
# The linear analysis of a preset through the API (docs/analysis.md): each
# law's verdict, its least stable pole and, for a stable loop, its margins at
# joint 1. Needs curl and python3 (for reading JSON only).
#   FLEXTUNE_URL=http://127.0.0.1:8080/api/v1 api/examples/analyze_first_screen.sh [PRESET]
set -euo pipefail
api="${FLEXTUNE_URL:-http://127.0.0.1:8080/api/v1}"
preset="${1:-paper-claim}"

curl --silent --show-error --fail-with-body -X POST -H 'Content-Type: application/json' \
  --data "{\"scenario\": \"$preset\", \"frequency_response\": {\"joints\": [1], \"points\": 200}}" "$api/analysis" |
  python3 -c '
import json, sys
result = json.load(sys.stdin)
print(result["scenario"])
for law in result["laws"]:
    pole = law["poles"][0]
    where = "z = %.4g%+.4gj" % tuple(pole["z"]) if law["timing"] == "sampled" else "s = %.4g%+.4gj 1/s" % tuple(pole["s"])
    states = ", ".join(d["state"] for d in pole["dominant_states"])
    line = "  %-22s %-8s least stable pole %s (%s)" % (law["law"], "stable" if law["stable"] else "UNSTABLE", where, states)
    m = law["loops"][0]["margins"]
    if m["closed_loop_stable"] and m["disk_margin"] is not None:
        line += "; joint 1 disk margin %.3g" % m["disk_margin"]
    print(line)
'
