#!/usr/bin/env bash
# README's second command: install what is missing, build everything, run the whole test suite (CTest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh --no-run
cmake --build build
ctest --test-dir build --output-on-failure -j2
