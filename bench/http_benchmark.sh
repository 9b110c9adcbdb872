#!/usr/bin/env bash
# HTTP benchmark: POST /api/v1/simulations with presets/paper-table4.json (the
# paper's three laws) at 16 concurrent connections for 10 s with wrk, against
# `flextune serve` started here on a free 127.0.0.1 port. Bounded: wrk stops
# after the duration and the server is stopped on exit.
#   bench/http_benchmark.sh [BUILD_DIR] [QUERY]     e.g. QUERY="points=0"
# Environment: CONNECTIONS (16), DURATION (10s), THREADS (server threads, 2),
# MAX_SIMULATIONS (server's cap, 16: one per connection, so none gets 429).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-${FLEXTUNE_BUILD_DIR:-$root/build}}"
query="${2:-}"
connections="${CONNECTIONS:-16}"
duration="${DURATION:-10s}"
threads="${THREADS:-2}"
max_simulations="${MAX_SIMULATIONS:-16}"
command -v wrk >/dev/null || { echo "http_benchmark: wrk is missing (scripts/setup installs it)" >&2; exit 1; }

source "$root/scripts/lib/scratch_server.sh"
start_scratch_server "$build_dir/cli/flextune" --threads "$threads" --max-simulations "$max_simulations" --quiet

url="${address}api/v1/simulations${query:+?$query}"
echo "http_benchmark: wrk -t2 -c$connections -d$duration --latency -s bench/http_post_scenario.lua $url"
echo "  server: --threads $threads --max-simulations $max_simulations; $(nproc) cores"
FLEXTUNE_SCENARIO="$root/presets/paper-table4.json" \
  wrk -t2 -c"$connections" -d"$duration" --timeout 10s --latency -s "$root/bench/http_post_scenario.lua" "$url"
