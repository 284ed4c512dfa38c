#!/usr/bin/env bash
# The README's test command: set up, build, run every test (GoogleTest under CTest; the
# kept fuzzing inputs of tests/fuzz/corpus included; fuzzing itself is scripts/fuzz.sh,
# docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
unset DISPLAY   # rendering must work with no X server
(cd build && ctest --output-on-failure --parallel "$(nproc)" --timeout 1500)
