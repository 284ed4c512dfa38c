#!/usr/bin/env bash
# BENCHMARKS.md table 1: crater against LAMMPS on the same work, 1 and 2 cores, run
# alternately. Needs the reference beds (crater prepare writes bed.data):
#   build/app/crater prepare scenes/2d_reference_10000.toml -o beds/2d
#   build/app/crater prepare scenes/3d_reference_50000.toml -o beds/3d
# usage: bash bench/lammps_comparison.sh BEDS_DIR [REPEATS]
set -euo pipefail
cd "$(dirname "$0")/.."
beds=${1:?usage: bench/lammps_comparison.sh BEDS_DIR [REPEATS]}
repeats=${2:-5}
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(date -u +%F)"
# crater's pair loop runs 8 lanes with AVX-512 and 4 with AVX2 (BENCHMARKS.md, table 1)
echo "vectors: -march=native is $(g++ -march=native -Q --help=target 2>/dev/null | sed -n 's/^ *-march=[[:space:]]*//p' | head -1), $(grep -q avx512f /proc/cpuinfo && echo AVX-512 || echo 'AVX2, no AVX-512')"
echo "LAMMPS: $(lmp -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - *//p' | head -1)"
if [ -f "$beds/2d/bed.data" ]; then
  echo; echo "2D reference bed, impact at V0/V_a = 0.03, 10000 steps:"
  ./build/bench/lammps_comparison scenes/2d_reference_10000.toml "$beds/2d/bed.data" --steps 10000 --repeats "$repeats" --work /tmp/crater_cmp_2d
fi
if [ -f "$beds/3d/bed.data" ]; then
  echo; echo "3D reference bed, impact at V0/V_a = 0.03, 2000 steps:"
  ./build/bench/lammps_comparison scenes/3d_reference_50000.toml "$beds/3d/bed.data" --steps 2000 --repeats "$repeats" --work /tmp/crater_cmp_3d
fi
