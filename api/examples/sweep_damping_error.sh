#!/usr/bin/env bash
# Sweeps MBC's joint-damping model error with POST /sensitivity, then does
# the same by hand with several POST /simulations (a changed model error in
# each), printing max |ex| against the error.
#   FLEXTUNE_URL=http://127.0.0.1:8080/api/v1 api/examples/sweep_damping_error.sh
set -euo pipefail
api="${FLEXTUNE_URL:-http://127.0.0.1:8080/api/v1}"
post() { curl --silent --show-error --fail-with-body -X POST -H 'Content-Type: application/json' --data-binary "$2" "$api/$1"; }

echo "POST /sensitivity, damping error -20 .. 20 %:"
post sensitivity '{"scenario": "paper-table4", "law": "MBC", "parameter": "model_error_percent.damping",
                   "from": -20, "to": 20, "step": 20}' |
  python3 -c '
import json, sys
for p in json.load(sys.stdin)["points"]:
    print("  %+6.1f %%  max|ex| %.4g mm" % (p["value"], p["laws"][0]["metrics"]["max_abs_ex_m"] * 1e3))
'

echo "Several POST /simulations, damping error -10 and +10 %:"
scenario="$(curl --silent --show-error --fail-with-body "$api/presets/paper-table4")"
for error in -10 10; do
  body="$(python3 -c '
import json, sys
s = json.loads(sys.argv[1])
s["laws"] = [law for law in s["laws"] if law["law"] == "mbc"]
s["model_error_percent"] = {"damping": float(sys.argv[2])}
print(json.dumps(s))
' "$scenario" "$error")"
  post "simulations?points=0" "$body" |
    python3 -c 'import json, sys; m = json.load(sys.stdin)["laws"][0]["metrics"]; print("  %+6.1f %%  max|ex| %.4g mm" % (float(sys.argv[1]), m["max_abs_ex_m"] * 1e3))' "$error"
done
