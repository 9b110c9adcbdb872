#!/usr/bin/env bash
# Compares two presets with POST /comparisons and writes the table as
# Markdown and CSV, and the whole bundle (scenarios, series, table) as JSON.
#   FLEXTUNE_URL=http://127.0.0.1:8080/api/v1 api/examples/export_comparison.sh [OUT_DIR]
set -euo pipefail
api="${FLEXTUNE_URL:-http://127.0.0.1:8080/api/v1}"
out="${1:-.}"
mkdir -p "$out"
request='{"scenarios": ["paper-table4", "mbc-damping-error"]}'
for format in markdown csv; do
  extension=$([ "$format" = markdown ] && echo md || echo csv)
  curl --silent --show-error --fail-with-body -X POST -H 'Content-Type: application/json' --data-binary "$request" \
    "$api/comparisons?format=$format" -o "$out/comparison.$extension"
done
# The server names the bundle in Content-Disposition; -J keeps that name.
(cd "$out" && curl --silent --show-error --fail-with-body -X POST -H 'Content-Type: application/json' \
  --data-binary "$request" -O -J "$api/comparisons?format=bundle&points=200")
cat "$out/comparison.md"
echo "wrote $out/comparison.md, $out/comparison.csv, $out/flextune-comparison.json"
