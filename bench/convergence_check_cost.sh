#!/usr/bin/env bash
# What the convergence check costs the server: POST /api/v1/simulations for
# presets/paper-table4.json (continuous, CVODE) and
# presets/paper-table4-sampled.json (10 kHz, RK4), each RUNS times without and
# with check_convergence=true, one request at a time, against `flextune serve`
# started here on a free 127.0.0.1 port (stopped on exit). Prints the median
# of the server's own duration_ms per case and the ratio. Each request asks
# for a different `points`, so the response cache never answers it.
#   bench/convergence_check_cost.sh [BUILD_DIR]      Environment: RUNS (5), VERBOSE (print every request)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-${FLEXTUNE_BUILD_DIR:-$root/build}}"
runs="${RUNS:-5}"  # at most the 19 columns below
# One distinct column list per request (the cache keys on it); y_m warms up.
columns=(qd1_rad qd2_rad q1_rad q2_rad qe1_rad qe2_rad qe_est1_rad qe_est2_rad deflection1_rad deflection2_rad xd_m yd_m
  x_m ex_m ey_m e1_rad e2_rad torque1_N_m torque2_N_m)
source "$root/scripts/lib/scratch_server.sh"
start_scratch_server "$build_dir/cli/flextune"

median_ms() {  # the median duration_ms of the log lines matching $1
  grep -F "$1" "$scratch/stderr" | sed -E 's/.*duration_ms=([0-9.]+).*/\1/' | sort -n | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'
}
for preset in paper-table4 paper-table4-sampled; do
  post() {
    curl -sf -o /dev/null -X POST -H 'Content-Type: application/json' --data @"$root/presets/$preset.json" \
      "${address}api/v1/simulations?points=0&columns=$1&check_convergence=$2&preset=$preset"
  }
  post y_m false  # warm-up, not counted: its column list is not in the cases below
  for check in false true; do
    for column in "${columns[@]:0:$runs}"; do post "$column" "$check"; done
  done
  [ -n "${VERBOSE:-}" ] && grep -F "preset=$preset\"" "$scratch/stderr" >&2
  plain="$(median_ms "check_convergence=false&preset=$preset\"" | tail -1)"
  checked="$(median_ms "check_convergence=true&preset=$preset\"")"
  echo "$preset: ${plain} ms unchecked, ${checked} ms checked, x$(awk -v a="$checked" -v b="$plain" 'BEGIN {printf "%.2f", a / b}') (median of $runs)"
done
