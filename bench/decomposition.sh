#!/usr/bin/env bash
# BENCHMARKS.md section 9: one impact shared among 2 MPI ranks (the domain decomposition,
# one thread each) against one rank on 1 and 2 threads and against LAMMPS on 1 and 2 ranks,
# the same work as section 1 (bench/lammps_comparison: the reference bed, the intruder
# launched at V0/V_a = 0.03, the same steps). First lammps_comparison's own alternating
# table (LAMMPS and crater's threads), then REPEATS runs of crater over 2 ranks; the
# id-ordered digests of the one-rank and two-rank runs must agree (bitwise the same run).
# usage: bash bench/decomposition.sh BEDS_DIR [REPEATS]
#   BEDS_DIR/2d/bed.data, BEDS_DIR/3d/bed.data: crater prepare of the reference scenes
#   TILE2D, TILE3D: the bed that many times side by side along x (lammps_comparison --tile:
#   2D 100 gives 10^6 disks, 3D 5 gives 250000 spheres), STEPS2D, STEPS3D the steps
#   (default 1 and 1, 10000 and 2000 steps)
set -euo pipefail
cd "$(dirname "$0")/.."
beds=${1:?usage: bench/decomposition.sh BEDS_DIR [REPEATS]}
repeats=${2:-3}
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(date -u +%F)"
for dim in 2d 3d; do
  [ -f "$beds/$dim/bed.data" ] || continue
  if [ "$dim" = 2d ]; then scene=scenes/2d_reference_10000.toml steps=${STEPS2D:-10000} tile=${TILE2D:-1}
  else scene=scenes/3d_reference_50000.toml steps=${STEPS3D:-2000} tile=${TILE3D:-1}; fi
  echo; echo "$dim reference bed x $tile along x, impact at V0/V_a = 0.03, $steps steps:"
  ./build/bench/lammps_comparison "$scene" "$beds/$dim/bed.data" --steps "$steps" --repeats "$repeats" --tile "$tile" \
    --work "/tmp/crater_dd_$dim"
  ./build/bench/lammps_comparison "$scene" "$beds/$dim/bed.data" --steps "$steps" --repeats 1 --crater-only 2 --tile "$tile" \
    --work "/tmp/crater_dd_$dim" | grep digest
  OMP_WAIT_POLICY=passive mpirun --allow-run-as-root --oversubscribe -np 2 ./build/bench/lammps_comparison "$scene" \
    "$beds/$dim/bed.data" --steps "$steps" --repeats "$repeats" --decomposed 1 --tile "$tile" --work "/tmp/crater_dd_$dim"
done
