#!/usr/bin/env bash
# The README's main job: set up, build, then a demo impact: 1000 disks poured and settled
# (cached by their hash after the first time), hit at V0/V_a = 0.03, with the in-situ
# force-chain and displacement videos, VTU frames for ParaView, run.h5, the study's
# supplemental video set rendered afterwards, and the analysis tables and plots.
# Usage: bash scripts/demo.sh [DIR]   (default demo-run/)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
unset DISPLAY   # everything renders off-screen
out=${1:-demo-run}
crater=./build/app/crater
scene=scenes/demo_2d_1000.toml
$crater info "$scene"
$crater run "$scene" -o "$out"
$crater render "$out" --supplemental "$out"
$crater analyze "$out"
echo
echo "demo: written into $out/"
echo "  videos:  in situ $(cd "$out" && ls videos/*.mp4 | tr '\n' ' ')"
echo "           supplemental $(cd "$out" && ls videos/supplemental/*.mp4 | tr '\n' ' ')"
echo "  ParaView: $out/vtu/run.pvd (state script: $out/vtu/*.py)"
echo "  archive: $out/run.h5; series: intruder.csv wall.csv energy.csv; summary.csv"
echo "  plots:   $out/plots/"
