#!/usr/bin/env bash
# The study's campaign (docs/REPRODUCTION.md): one command per figure.
#
#   bash bench/study/reproduce.sh FIGURE [OUT]      (OUT default: study-runs/)
#
# FIGURE:
#   peak-force-2d  8 speeds V0/V_a 0.008 .. 0.25 on the 2D reference bed (10000 disks),
#                  with frames: Fig. 2(a),(c),(e),(f), 3(a),(b), 4, 5(a); OUT/2d_10000/
#   anisotropy-2d  the study's B = 0.2 and 0.5 on the 2D reference bed, frames every 10 steps
#                  for 60 ms: Fig. 4; OUT/2d_10000_anisotropy/
#   size-2d        3 speeds on the 2D 40000-disk bed: the size check of Fig. 2(c); OUT/2d_40000/
#   stiff-2d       3 speeds on a 2D bed with k_n ten times larger: the stiffness check of
#                  Fig. 2(c); OUT/2d_10000_stiff/
#   peak-force-3d  6 speeds V0/V_a 0.008 .. 0.13 on the 3D reference bed (50000 spheres),
#                  each stopped at 0.2 s: Fig. 2(b),(d), 3(c),(d), 5(b); OUT/3d_50000/
#   size-3d        4 speeds on a 3D bed of 100000 spheres (42 D x 42 D): the size check of
#                  Fig. 2(d); OUT/3d_100000/
#   trajectories-3d  V0/V_a = 0.008 and 0.03 on the 3D reference bed until the intruder
#                  rests (or 0.8 s): Fig. 2(b) inset; OUT/3d_50000_rest/
#   hertz-3d       5 speeds on a 3D Hertzian bed of 20000 spheres: the law check of Fig. 2(d);
#                  OUT/3d_hertz_20000/
#   videos         crater render --supplemental of the 2D runs at V0/V_a = 0.03 and 0.12
#                  (the study's supplemental videos); OUT/2d_10000/v0va_*/videos/supplemental/
#   videos-3d      the 3D reference impact at V0/V_a = 0.03 with frames, its supplemental
#                  videos (whole bed) and a force-chain still of a 4 D slab through the
#                  intruder's axis; OUT/3d_50000_frames/
#   claims         every claim's numbers from the sweeps above (bench/study/claims.py),
#                  into OUT/claims.txt
#   all            all of the above, in this order
#
# Each sweep prepares its bed on first use and caches it (~/.cache/crater/beds), runs the
# impacts (crater sweep: both cores), then `crater analyze` writes the tables and plots
# into SWEEP/plots/ and RUN/plots/. The run times on the 2-core development machine are in
# docs/REPRODUCTION.md.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
figure=${1:-}
out=${2:-study-runs}
crater=${CRATER:-$root/build/app/crater}   # CRATER: another build of crater
unset DISPLAY

usage() { sed -n '2,34p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
[[ -n "$figure" ]] || usage
case "$figure" in
  peak-force-2d|anisotropy-2d|size-2d|stiff-2d|peak-force-3d|size-3d|trajectories-3d|hertz-3d|videos|videos-3d|claims|all) ;;
  *) echo "reproduce.sh: unknown figure '$figure' (peak-force-2d, anisotropy-2d, size-2d, stiff-2d, peak-force-3d, size-3d, trajectories-3d, hertz-3d, videos, videos-3d, claims, all)" >&2; exit 2 ;;
esac

if [[ -z "${CRATER:-}" ]]; then bash "$root/scripts/build.sh"; fi
mkdir -p "$out"

sweep() {  # scene (in bench/study, or a path) name speeds
  local scene=$1 name=$2 speeds=$3
  local t0=$SECONDS
  [[ -f "$scene" ]] || scene="$here/$scene"
  "$crater" sweep "$scene" --v0-over-va "$speeds" -o "$out/$name" || echo "crater sweep $name: some speeds failed (see $out/$name/log.txt)"
  "$crater" analyze "$out/$name" --depth-count 7   # the study plots a + g at seven depths
  echo "$name: $((SECONDS - t0)) s" | tee -a "$out/run_times.txt"
}

variant() {  # parent name "what it changes" sed-expressions...: OUT/scenes/NAME.toml
  local parent=$1 name=$2 what=$3; shift 3
  mkdir -p "$out/scenes"
  { echo "# Study campaign, derived from bench/study/$parent by reproduce.sh: $what"
    sed -e '/^#/d' "$@" "$here/$parent"; } > "$out/scenes/$name.toml"
  echo "$out/scenes/$name.toml"
}

case "$figure" in
  peak-force-2d) sweep 2d_10000.toml 2d_10000 0.008,0.015,0.03,0.05,0.08,0.12,0.18,0.25 ;;
  anisotropy-2d)
    # frames every 10 steps (0.36 ms) for the first 60 ms, to resolve the a_n peak against the force peak
    sweep "$(variant 2d_10000.toml 2d_10000_anisotropy "run.h5 every 10 steps, 60 ms" -e 's/^hdf5_interval = 100/hdf5_interval = 10/' \
      -e 's/^v0_over_va = 0.03$/v0_over_va = 0.03\nmax_time = 0.06/' -e 's/^name = .*/name = "2D reference, 10000 disks, anisotropy frames"/')" \
      2d_10000_anisotropy 0.051,0.127 ;;
  size-2d) sweep 2d_40000.toml 2d_40000 0.015,0.03,0.08 ;;
  stiff-2d)
    # k_n ten times larger: V_a = 3878 m/s, dt sqrt(10) times shorter, its own bed, no frames
    sweep "$(variant 2d_10000.toml 2d_10000_stiff "k_n = 2e6 N/m, no frames" -e 's/^k_n = 2.0e5/k_n = 2.0e6/' -e '/^hdf5_interval/d' \
      -e 's/^name = .*/name = "2D stiff, 10000 disks, k_n = 2e6 N\/m"/')" 2d_10000_stiff 0.015,0.03,0.08 ;;
  peak-force-3d) sweep 3d_50000.toml 3d_50000 0.008,0.015,0.03,0.05,0.08,0.13 ;;
  size-3d) sweep 3d_100000.toml 3d_100000 0.008,0.03,0.08,0.13 ;;
  trajectories-3d)
    # until the intruder rests (or 0.8 s): the slow impacts still move at 3d_50000's 0.2 s
    sweep "$(variant 3d_50000.toml 3d_50000_rest "run to rest or 0.8 s" -e 's/^max_time = 0.2$/max_time = 0.8/' \
      -e 's/^name = .*/name = "3D reference, 50000 spheres, to rest"/')" 3d_50000_rest 0.008,0.03 ;;
  hertz-3d) sweep 3d_hertz_20000.toml 3d_hertz_20000 0.008,0.015,0.03,0.06,0.13 ;;
  videos)
    for r in "$out"/2d_10000/v0va_0.0300 "$out"/2d_10000/v0va_0.1200; do
      [[ -f "$r/run.h5" ]] || { echo "videos: $r/run.h5 missing; run peak-force-2d first" >&2; exit 1; }
      "$crater" render "$r" --supplemental "$r"
    done ;;
  videos-3d)
    sweep "$(variant 3d_50000.toml 3d_50000_frames "run.h5 every 100 steps" -e 's/^interval = 10$/interval = 10\nhdf5_interval = 100/' \
      -e 's/^name = .*/name = "3D reference, 50000 spheres, frames"/')" 3d_50000_frames 0.03
    "$crater" render "$out/3d_50000_frames/v0va_0.0300" --supplemental "$out/3d_50000_frames/v0va_0.0300"
    "$crater" render "$out/3d_50000_frames/v0va_0.0300" --view force-chains --slab 4 --still 4 --size 1280x720 \
      -o "$out/3d_50000_frames/force-chains_slab_14ms.png" ;;
  claims)
    sweeps=()
    for s in 2d_10000 2d_10000_anisotropy 2d_40000 2d_10000_stiff 3d_50000 3d_100000 3d_50000_rest 3d_hertz_20000; do [[ -f "$out/$s/sweep.csv" ]] && sweeps+=("$out/$s"); done
    [[ ${#sweeps[@]} -gt 0 ]] || { echo "claims: no sweep in $out yet" >&2; exit 1; }
    {
      python3 "$here/claims.py" "${sweeps[@]}"
      for group in "2d_10000 2d_40000 2d_10000_stiff" "3d_50000 3d_100000" "3d_50000 3d_hertz_20000"; do
        g=()
        for s in $group; do [[ -f "$out/$s/sweep.csv" ]] && g+=("$out/$s"); done
        if [[ ${#g[@]} -gt 1 ]]; then python3 "$here/claims.py" --together "${g[@]}"; fi
      done
    } | tee "$out/claims.txt" ;;
  all) for f in peak-force-2d anisotropy-2d size-2d stiff-2d peak-force-3d size-3d trajectories-3d hertz-3d videos videos-3d claims; do bash "$0" "$f" "$out"; done ;;
esac
