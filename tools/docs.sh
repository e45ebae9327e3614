#!/usr/bin/env bash
# Builds the manual: regenerates the reference tables from the program's own tables
# (docs/reference/generated/: `monotower manual-tables`, and the HDF5 datasets of small example runs,
# tools/hdf5_reference.py), then Sphinx with warnings as errors and the internal-link check.
# Usage: bash tools/docs.sh [BINARY [OUTDIR]]   (defaults: build/monotower, build/docs/html)
# Same as `cmake --build build --target docs`. Needs python3-sphinx, python3-myst-parser, furo (tools/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
binary="${1:-build/monotower}"
out="${2:-build/docs/html}"
for table in commands model-keys scenario-keys; do
  "$binary" manual-tables "$table" > "docs/reference/generated/$table.md.tmp"
  mv "docs/reference/generated/$table.md.tmp" "docs/reference/generated/$table.md"
done
/usr/bin/python3 tools/hdf5_reference.py "$binary" docs/reference/generated/hdf5-datasets.md
/usr/bin/python3 -m sphinx -W --keep-going -E -q -b html docs "$out"
/usr/bin/python3 tools/check_docs.py links "$out"
echo "docs: $out/index.html"
