#!/usr/bin/env bash
# BENCHMARKS.md, after table 6: the least CPU a 1920x1080 in-situ frame needs on this
# machine, against what issue 6's goal (a frame every 100 steps slows a 2D run by at most
# 30%) leaves for it. Three measurements:
#   1. the 2D reference impact without video (bench/insitu_cost.sh's runs, REPEATS of
#      them, 2 threads): ms per 100 steps, and so the budget, 30% of that on both cores;
#   2. H.264 encoding alone, on one core: the in-situ force-chain video those runs wrote
#      (15 frames) decoded to rgb24 and repeated to 150 frames, then encoded as crater's
#      encoder does (rgb24 in, yuv420p, CRF 18) with each preset, and the RGB -> yuv420p
#      conversion alone; core-ms per frame is ffmpeg's own -benchmark utime + stime;
#   3. llvmpipe's rasterisation of the 2D force-chain frame on one core
#      (bench/render_bench with LP_NUM_THREADS=1, median ms per frame of 9).
# usage: bash bench/insitu_bound.sh [WORK_DIR] [REPEATS]
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-/tmp/crater_insitu_bound}
repeats=${2:-3}
source bench/crater_setup.sh
bash bench/insitu_cost.sh "$work" "$repeats" > "$work/insitu.txt"
per100=$(grep -o '^off run [0-9]*: [0-9]* steps in [0-9.]* s' "$work/insitu.txt" |
         awk '{print $7 / $4 * 1e5}' | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
echo "simulation without video: median ${per100} ms per 100 steps (2 threads, $repeats runs)"
awk -v t="$per100" 'BEGIN {printf "budget for one frame every 100 steps at +30%%: %.1f ms wall, %.1f core-ms on 2 cores\n", 0.3 * t, 0.6 * t}'

raw=$work/frames.rgb
ffmpeg -v error -y -i "$(ls "$work"/on/videos/*.mp4)" -f rawvideo -pix_fmt rgb24 "$work/once.rgb"
for _ in $(seq 10); do cat "$work/once.rgb"; done > "$raw"
frames=$(( $(stat -c %s "$raw") / (1920 * 1080 * 3) ))
core_ms() {  # ffmpeg arguments after the raw input -> core-ms per frame
  ffmpeg -hide_banner -benchmark -nostats -loglevel info -y -f rawvideo -pix_fmt rgb24 -s 1920x1080 -r 30 -i "$raw" \
    -threads 1 "$@" 2>&1 | sed -n 's/^bench: utime=\([0-9.]*\)s stime=\([0-9.]*\)s.*/\1 \2/p' |
    awk -v n="$frames" '{printf "%.1f", ($1 + $2) * 1000 / n}'
}
echo "RGB -> yuv420p only: $(core_ms -pix_fmt yuv420p -f null -) core-ms per frame ($frames frames)"
for preset in ultrafast veryfast; do
  echo "x264 $preset, CRF 18, with the conversion: $(core_ms -c:v libx264 -preset "$preset" -crf 18 \
    -pix_fmt yuv420p "$work/$preset.mp4") core-ms per frame, mp4 $(stat -c %s "$work/$preset.mp4") bytes"
done
LP_NUM_THREADS=1 build/bench/render_bench --runs 9 | grep '^2d' | sed 's/^/llvmpipe on one core: /'
rm -f "$raw" "$work/once.rgb"
