#!/usr/bin/env bash
# Two builds of the engine against each other on a reference impact: runs each build's
# bench/lammps_comparison (crater only, no LAMMPS) in turn, REPEATS times, and prints every
# run's time and position digest and each build's median. The digests must agree for a
# change that is meant to leave the trajectories alone.
# usage: bash bench/engine_ab.sh BEDS_DIR 2d|3d STEPS REPEATS THREADS BUILD_DIR_A BUILD_DIR_B
#   BEDS_DIR/2d/bed.data, BEDS_DIR/3d/bed.data: crater prepare of the reference scenes
set -euo pipefail
cd "$(dirname "$0")/.."
beds=$1 dim=$2 steps=$3 repeats=$4 threads=$5
shift 5
scene=scenes/${dim}_reference_$([ "$dim" = 2d ] && echo 10000 || echo 50000).toml
declare -A times
for r in $(seq "$repeats"); do
  for b in "$@"; do
    line=$("$b/bench/lammps_comparison" "$scene" "$beds/$dim/bed.data" --steps "$steps" --repeats 1 \
      --crater-only "$threads" --work "/tmp/crater_engine_ab_$dim" 2>&1 | grep 'position digest')
    t=$(sed -n 's/.*: \([0-9.]*\) s,.*/\1/p' <<< "$line")
    echo "$b run $r: $t s, digest ${line##*digest }"
    times[$b]="${times[$b]:-} $t"
  done
done
for b in "$@"; do
  echo "$b: median $(tr ' ' '\n' <<< "${times[$b]}" | grep . | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}') s ($repeats runs, $threads threads)"
done
