#!/usr/bin/env bash
# Every table of BENCHMARKS.md, one after the other, each into OUT_DIR/tableN.txt (and
# OUT_DIR/insitu.txt, OUT_DIR/insitu_bound.txt): the commands BENCHMARKS.md lists above
# its tables, with fresh work directories, so that the beds tables 3-5 use are prepared
# by this build. Table 1 needs the reference beds in BEDS_DIR (BEDS_DIR/2d/bed.data, BEDS_DIR/3d/bed.data); missing
# ones are prepared first (2D about 1 minute, 3D about 20 on 2 cores). About 17 minutes
# with the beds on an idle 2-core machine. Run it on a machine with nothing else to do:
# every table is a timing.
# usage: bash bench/all_tables.sh BEDS_DIR OUT_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
beds=${1:?usage: bench/all_tables.sh BEDS_DIR OUT_DIR}
out=${2:?usage: bench/all_tables.sh BEDS_DIR OUT_DIR}
mkdir -p "$out"
crater=$PWD/build/app/crater
[ -x "$crater" ] || { echo "all_tables: no $crater: build first (bash scripts/build.sh)" >&2; exit 2; }
for dim in 2d 3d; do
  scene=scenes/${dim}_reference_$([ $dim = 2d ] && echo 10000 || echo 50000).toml
  if [ ! -f "$beds/$dim/bed.data" ]; then
    echo "all_tables: preparing $beds/$dim from $scene"
    "$crater" prepare "$scene" -o "$beds/$dim" --quiet
  fi
done
work=$(mktemp -d /tmp/crater_all_tables.XXXXXX)
export XDG_CACHE_HOME=$work/cache   # beds of the scenes run below: prepared by this build
step() { echo "$(date -u +%T) $1"; }
step "table 1"; bash bench/lammps_comparison.sh "$beds" 5 > "$out/table1.txt" 2>&1
step "table 2"; OMP_NUM_THREADS=1 build/bench/cost_growth --steps 200 --repeats 3 > "$out/table2.txt" 2>&1
step "table 3"; bash bench/dt_convergence.sh "$work/dt_convergence" > "$out/table3.txt" 2>&1
step "table 4"; bash bench/feature_cost.sh "$work/feature_cost" 5 2 > "$out/table4.txt" 2>&1
step "table 5"; bash bench/stability.sh "$work/stability" > "$out/table5.txt" 2>&1
step "table 6"
for v in force-chains displacement velocity quantity photoelastic; do
  env -u DISPLAY build/bench/render_bench --runs 5 --view "$v"
done > "$out/table6.txt" 2>&1
env -u DISPLAY build/bench/render_bench --runs 5 --view force-chains --view displacement --view velocity >> "$out/table6.txt" 2>&1
step "in-situ"; bash bench/insitu_cost.sh "$work/insitu" 3 > "$out/insitu.txt" 2>&1
step "in-situ bound"; bash bench/insitu_bound.sh "$work/insitu_bound" 3 > "$out/insitu_bound.txt" 2>&1
step "done: $out"
rm -rf "$work"
