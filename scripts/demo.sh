#!/usr/bin/env bash
# The README's main job: set up, build, and run the demo scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=${1:-demo-run}
./build/app/crater info scenes/demo_2d_1000.toml
