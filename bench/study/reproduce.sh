#!/usr/bin/env bash
# The study's campaign on its own parameters (docs/REPRODUCTION.md): one command per figure.
#
#   bash bench/study/reproduce.sh FIGURE [OUT]      (OUT default: study-runs/)
#
# Every impact runs to rest: the intruder slower than 0.05 m/s for 50 t_col (the scenes'
# [intruder] rest_speed; max_time = 5 s only bounds a run, and a run that reaches it says
# "stopped (limit)" in its summary). Rerunning a figure skips the finished runs and goes on
# with a stopped or killed one from its checkpoint (crater sweep --resume).
#
# FIGURE:
#   peak-force-2d  11 speeds V0/V_a 0.0025 (the study's B = 0.01) .. 0.25 on the 2D 10000-disk
#                  beds of seeds 1-3, no frames: Fig. 2(a),(c), 3(a),(b), 5(a); OUT/2d_10000/seed_K/
#   frames-2d      V0/V_a 0.0025, 0.03 and 0.25 on the seed-1 bed with frames every 100 steps
#                  and the energy ledger, to rest: Fig. 2(e),(f), the energy budget and the
#                  videos 2-6; OUT/2d_10000_frames/
#   anisotropy-2d  the study's B = 0.01, 0.1, 0.2 and 0.5 on the seed-1 bed, frames every
#                  25 steps (t_col/2) for the first 60 ms: Fig. 4; OUT/2d_10000_anisotropy/
#   size-2d        4 speeds on the 2D 40000-disk bed: the size check of Fig. 2(c); OUT/2d_40000/
#   stiff-2d       4 speeds on a 2D bed with k_n ten times larger: the stiffness check of
#                  Fig. 2(c); OUT/2d_10000_stiff/
#   early-3d       the same 8 speeds on the same beds, each run stopped 50 ms after the launch
#                  (the early stage only: F_max, the pulse, the wall): Fig. 2(d), 3(c);
#                  OUT/3d_50000_early/seed_K/
#   peak-force-3d  8 speeds V0/V_a 0.008 .. 0.25 on the 3D 50000-sphere bed, seeds 1-3:
#                  Fig. 2(b),(d), 3(c),(d), 5(b); OUT/3d_50000/seed_K/
#   size-3d        4 speeds on the 3D 250000-sphere bed: the size check of Fig. 2(d);
#                  OUT/3d_250000/
#   hertz-3d       5 speeds on a 3D Hertzian bed of 20000 spheres: the law check of Fig. 2(d);
#                  OUT/3d_hertz_20000/
#   early-hertz-3d the same, each run stopped 50 ms after the launch; OUT/3d_hertz_20000_early/
#   videos         the study's supplemental set, 1920x1080 H.264: 1 the pulse in the 40000-disk
#                  bed (B = 0.1, frames every 10 steps for 40 ms), 2-3 force chains at B = 0.01
#                  and 0.118, 4 the displacement near the bottom, 5-6 velocity at low and high
#                  speed around the intruder (from frames-2d's runs); OUT/videos/
#   claims         every claim's numbers from the sweeps above (bench/study/claims.py),
#                  into OUT/claims.txt
#   all            all of the above, in this order
#
# JOBS=N: impacts run at once (crater sweep --jobs; default crater sweep's choice).
# Each sweep prepares its bed on first use and caches it (~/.cache/crater/beds, or
# CRATER_BED_CACHE), runs the impacts (crater sweep: both cores), then `crater analyze`
# writes the tables and plots into SWEEP/plots/ and RUN/plots/ (with several seeds, pooled
# over the beds into OUT/NAME/plots/). The wall time of each figure goes to OUT/run_times.txt.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
figure=${1:-}
out=${2:-study-runs}
crater=${CRATER:-$root/build/app/crater}   # CRATER: another build of crater
unset DISPLAY

usage() { sed -n '2,40p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
[[ -n "$figure" ]] || usage
figures="peak-force-2d frames-2d anisotropy-2d size-2d stiff-2d early-3d early-hertz-3d peak-force-3d size-3d hertz-3d videos claims"
case " $figures all " in
  *" $figure "*) ;;
  *) echo "reproduce.sh: unknown figure '$figure' (${figures// /, }, all)" >&2; exit 2 ;;
esac

if [[ -z "${CRATER:-}" ]]; then bash "$root/scripts/build.sh"; fi
mkdir -p "$out"

# The speeds of the study's figures, V0/V_a (B = 3.937 V0/V_a for the Hooke law)
speeds_2d=0.0025,0.008,0.015,0.03,0.04,0.05,0.06,0.08,0.12,0.18,0.25
speeds_3d=0.008,0.015,0.03,0.05,0.08,0.12,0.18,0.25
speeds_check=0.008,0.03,0.08,0.25

variant() {  # parent name "what it changes" sed-expressions...: OUT/scenes/NAME.toml
  local parent=$1 name=$2 what=$3; shift 3
  mkdir -p "$out/scenes"
  { echo "# Study campaign, derived from bench/study/$parent by reproduce.sh: $what"
    sed -e '/^#/d' "$@" "$here/$parent"; } > "$out/scenes/$name.toml"
  echo "$out/scenes/$name.toml"
}

run_sweep() {  # scene speeds dir: a new sweep, or the rest of a stopped one
  local scene=$1 speeds=$2 dir=$3 status=0
  if [[ -f "$dir/sweep_plan.txt" ]]; then
    if [[ -f "$dir/sweep.csv" ]] && [[ -z "$(find "$dir" -mindepth 2 -maxdepth 2 -name FAILED)" ]] &&
       [[ $(find "$dir" -mindepth 2 -maxdepth 2 -name summary.csv | wc -l) -eq $(tr ',' '\n' <<< "$speeds" | wc -l) ]]; then
      echo "$dir: every run finished (kept)"
      return 0
    fi
    "$crater" sweep --resume "$dir" ${JOBS:+--jobs "$JOBS"} || status=$?
  else
    "$crater" sweep "$scene" --v0-over-va "$speeds" -o "$dir" ${JOBS:+--jobs "$JOBS"} || status=$?
  fi
  # Ctrl-C or SIGTERM (130, 143): stop the figure here, a rerun resumes; a failed run goes on
  case $status in
    0) ;;
    130|143) echo "$dir: interrupted; rerun the figure to resume" >&2; exit "$status" ;;
    *) echo "crater sweep $dir: some speeds failed (see their FAILED)" ;;
  esac
}

sweep() {  # scene (in bench/study, or a path) name speeds
  local scene=$1 name=$2 speeds=$3 t0=$SECONDS
  [[ -f "$scene" ]] || scene="$here/$scene"
  run_sweep "$scene" "$speeds" "$out/$name"
  "$crater" analyze "$out/$name" --depth-count 7   # the study plots a + g at seven depths
  echo "$name: $((SECONDS - t0)) s" | tee -a "$out/run_times.txt"
}

realisations() {  # scene name speeds seeds [sed expressions...]: one sweep per bed seed, pooled
  local scene=$1 name=$2 speeds=$3 seeds=$4 t0=$SECONDS
  shift 4
  local extra=("$@")
  for k in $seeds; do
    local edits=(-e "s/^seed = 1$/seed = $k/" -e "s/^name = \"\\(.*\\)\"/name = \"\\1, bed seed $k\"/" "${extra[@]}")
    # no frames and no energy ledger: a step is 4 to 6 times cheaper without them
    # (BENCHMARKS.md section 4); frames-2d runs the speeds that need them
    edits+=(-e '/^hdf5_interval/d' -e 's/^\[output\]$/[output]\nenergy_csv = false/')
    run_sweep "$(variant "$scene" "${name}_seed_$k" "the bed of seed $k" "${edits[@]}")" "$speeds" "$out/$name/seed_$k"
  done
  "$crater" analyze "$out/$name" --realisations --depth-count 7
  echo "$name: $((SECONDS - t0)) s" | tee -a "$out/run_times.txt"
}

case "$figure" in
  peak-force-2d) realisations 2d_10000.toml 2d_10000 "$speeds_2d" "1 2 3" ;;
  frames-2d) sweep 2d_10000.toml 2d_10000_frames 0.0025,0.03,0.25 ;;
  anisotropy-2d)
    # B = 0.01, 0.1, 0.2, 0.5; frames every 25 steps (t_col/2) for the first 60 ms
    sweep "$(variant 2d_10000.toml 2d_10000_anisotropy "run.h5 every 25 steps, 60 ms" -e 's/^hdf5_interval = 100/hdf5_interval = 25/' \
      -e 's/^max_time = 5.0 .*/max_time = 0.06/' -e 's/^name = .*/name = "2D reference, 10000 disks, anisotropy frames"/')" \
      2d_10000_anisotropy 0.00254,0.0254,0.0508,0.127 ;;
  size-2d) sweep 2d_40000.toml 2d_40000 "$speeds_check" ;;
  stiff-2d)
    # k_n ten times larger: V_a = 3873 m/s, dt sqrt(10) times shorter, its own bed, no frames
    sweep "$(variant 2d_10000.toml 2d_10000_stiff "k_n = 2e6 N/m, no frames" -e 's/^k_n = 2.0e5/k_n = 2.0e6/' -e '/^hdf5_interval/d' \
      -e 's/^\[output\]$/[output]\nenergy_csv = false/' \
      -e 's/^name = .*/name = "2D stiff, 10000 disks, k_n = 2e6 N\/m"/')" 2d_10000_stiff "$speeds_check" ;;
  peak-force-3d) realisations 3d_50000.toml 3d_50000 "$speeds_3d" "1 2 3" ;;
  early-3d)
    # the early stage alone: every run stops 50 ms after the launch, a stated time, the same
    # for all (the pulse's round trip through the 9.4 m bed takes about 15 ms)
    realisations 3d_50000.toml 3d_50000_early "$speeds_3d" "1 2 3" \
      -e 's/^max_time = 5.0 .*/max_time = 0.05                      # s: the early stage only, a stated time/' \
      -e 's/^name = "3D reference, 50000 spheres/name = "3D reference, 50000 spheres, first 50 ms/' ;;
  size-3d) sweep 3d_250000.toml 3d_250000 "$speeds_check" ;;
  hertz-3d) sweep 3d_hertz_20000.toml 3d_hertz_20000 0.008,0.015,0.03,0.08,0.25 ;;
  early-hertz-3d)
    # as early-3d, for the Hertz law: its 5 speeds, each run stopped 50 ms after the launch
    sweep "$(variant 3d_hertz_20000.toml 3d_hertz_20000_early "each run stopped 50 ms after the launch" \
      -e 's/^max_time = 5.0 .*/max_time = 0.05                      # s: the early stage only, a stated time/' \
      -e 's/^name = "3D Hertz, 20000 spheres/name = "3D Hertz, 20000 spheres, first 50 ms/')" \
      3d_hertz_20000_early 0.008,0.015,0.03,0.08,0.25 ;;
  videos)
    t0=$SECONDS
    # 1: the pulse through the 40000-disk bed at B = 0.1, frames every 10 steps for 40 ms
    run_sweep "$(variant 2d_40000.toml 2d_40000_pulse "run.h5 every 10 steps, 40 ms" \
      -e 's/^interval = 10$/interval = 10\nhdf5_interval = 10/' -e 's/^energy_csv = false.*/energy_csv = true/' -e 's/^max_time = 5.0 .*/max_time = 0.04/' \
      -e 's/^name = .*/name = "2D reference, 40000 disks, pulse frames"/')" 0.0254 "$out/2d_40000_pulse"
    # 2-6 from frames-2d's runs, every 2nd frame (1.29 ms of simulated time per video frame);
    # V0/V_a 0.0025 and 0.03 are the study's B = 0.01 and, nearest the campaign's speeds, 0.1
    # (B = 0.118); the 40000-disk run is at B = 0.1 itself (V0/V_a 0.0254)
    f=$out/2d_10000_frames
    for r in "$out/2d_40000_pulse/v0va_0.0254" "$f/v0va_0.0025" "$f/v0va_0.0300" "$f/v0va_0.2500"; do
      [[ -f "$r/run.h5" ]] || { echo "videos: $r/run.h5 missing; run frames-2d first" >&2; exit 1; }
    done
    mkdir -p "$out/videos"
    video() {  # run name crater-render-options...: OUT/videos/NAME.mp4, 1920x1080 H.264
      local run=$1 name=$2; shift 2
      [[ -f "$out/videos/$name.mp4" ]] && { echo "$out/videos/$name.mp4: kept"; return 0; }
      "$crater" render "$run" --size 1920x1080 "$@" -o "$out/videos/$name.mp4"
    }
    video "$out/2d_40000_pulse/v0va_0.0254" 1-pulse-propagation-40000-B0.1 --view quantity --quantity speed --log
    video "$f/v0va_0.0025" 2-force-chains-B0.01 --view force-chains --every 2
    video "$f/v0va_0.0300" 3-force-chains-B0.118 --view force-chains --every 2
    video "$f/v0va_0.0025" 4-displacement-bottom-x40-B0.01 --view displacement --magnify 40 --bottom 0.3 --every 2
    video "$f/v0va_0.0025" 5-velocity-B0.01 --view velocity --camera follow --every 2
    video "$f/v0va_0.2500" 6-velocity-B0.98 --view velocity --camera follow --every 2
    echo "videos: $((SECONDS - t0)) s" | tee -a "$out/run_times.txt" ;;
  claims)
    sweeps=()
    for s in 2d_10000/seed_1 2d_10000_frames 2d_10000_anisotropy 2d_40000 2d_10000_stiff 3d_50000/seed_1 3d_250000 3d_hertz_20000; do
      [[ -f "$out/$s/sweep.csv" ]] && sweeps+=("$out/$s")
    done
    [[ ${#sweeps[@]} -gt 0 ]] || { echo "claims: no sweep in $out yet" >&2; exit 1; }
    {
      python3 "$here/claims.py" "${sweeps[@]}"
      # the numbers over the bed realisations (mean +- sd per speed, intervals of the fits)
      for r in 2d_10000 3d_50000_early 3d_50000; do
        if [[ -f "$out/$r/plots/realisations.csv" ]]; then python3 "$here/claims.py" --realisations "$out/$r"; fi
      done
      for group in "2d_10000/seed_1 2d_40000 2d_10000_stiff" "3d_50000/seed_1 3d_250000" "3d_50000/seed_1 3d_hertz_20000"; do
        g=()
        for s in $group; do [[ -f "$out/$s/sweep.csv" ]] && g+=("$out/$s"); done
        if [[ ${#g[@]} -gt 1 ]]; then python3 "$here/claims.py" --together "${g[@]}"; fi
      done
    } | tee "$out/claims.txt" ;;
  all) for f in $figures; do bash "$0" "$f" "$out"; done ;;
esac
