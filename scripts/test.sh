#!/usr/bin/env bash
# The README's test command: set up, build, run every test (GoogleTest under CTest), then a
# short fuzzing run of every reader of files from elsewhere under AddressSanitizer and
# UndefinedBehaviorSanitizer (scripts/fuzz.sh: each kept input of tests/fuzz/corpus
# replayed, then 20 s of fuzzing per reader; docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
unset DISPLAY   # rendering must work with no X server
(cd build && ctest --output-on-failure --parallel "$(nproc)" --timeout 1500)
bash scripts/fuzz.sh 20
