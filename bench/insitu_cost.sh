#!/usr/bin/env bash
# BENCHMARKS.md, after table 6: what in-situ video costs a run. The 2D reference impact for
# 0.05 s (1400 steps, its bed prepared as the scene says, no energy.csv) without video, with
# one [[video]] force-chains table at 1920x1080 (a frame every 100 steps, the default x264
# preset) and the same with preset = "ultrafast"; the three alternate REPEATS times. Prints
# each run's "N steps in T s" and the videos' size, codec, frame size and frame count
# (ffprobe).
# usage: bash bench/insitu_cost.sh [WORK_DIR] [REPEATS]
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-/tmp/crater_insitu_cost}
repeats=${2:-3}
source bench/crater_setup.sh
sed -e 's/^interval = 100$/interval = 100\nenergy_csv = false/' \
    -e 's/^v0_over_va = 0.03$/v0_over_va = 0.03\nmax_time = 0.05/' scenes/2d_reference_10000.toml > "$work/insitu_off.toml"
cp "$work/insitu_off.toml" "$work/insitu_on.toml"
printf '\n[[video]]\nview = "force-chains"\ninterval = 100\n' >> "$work/insitu_on.toml"
cp "$work/insitu_on.toml" "$work/insitu_uf.toml"
printf 'preset = "ultrafast"\n' >> "$work/insitu_uf.toml"
for r in $(seq "$repeats"); do
  for v in off on uf; do
    rm -rf "${work:?}/$v"
    "$crater" run "$work/insitu_$v.toml" -o "$work/$v" -q > /dev/null 2>&1
    echo "$v run $r: $(grep -o '[0-9]* steps in [0-9.]* s' "$work/$v/log.txt" | tail -1)"
  done
done
for v in on uf; do
  f=$(ls "$work/$v"/videos/*.mp4)
  echo "$v: $(stat -c %s "$f") bytes, $(ffprobe -v error -select_streams v:0 -count_frames \
    -show_entries stream=codec_name,width,height,nb_read_frames -of csv=p=0 "$f")"
done
