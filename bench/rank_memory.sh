#!/usr/bin/env bash
# BENCHMARKS.md section 9, memory per rank: crater run of the 2D reference bed laid 100 times
# along x (10^6 disks) and of the 3D one laid 5 times (250000 spheres), the intruder at
# V0/V_a = 0.03 (lammps_comparison --tile writes the start as a LAMMPS data file), STEPS2D and
# STEPS3D steps (default 300 and 200), on 1 rank and over 2 MPI ranks, 1 thread each. Prints
# each run's peak resident memory per process (/usr/bin/time), the log's memory and
# decomposition lines, and whether the run over ranks wrote the one-rank intruder.csv; then
# the same over 2 ranks from the bed as a crater checkpoint (the one-rank run's reference.h5,
# which every rank reads in part).
# usage: bash bench/rank_memory.sh BEDS_DIR [WORK_DIR]
#   BEDS_DIR/2d/bed.data, BEDS_DIR/3d/bed.data: crater prepare of the reference scenes
set -euo pipefail
cd "$(dirname "$0")/.."
beds=${1:?usage: bench/rank_memory.sh BEDS_DIR [WORK_DIR]}
work=${2:-/tmp/crater_rank_memory}
mkdir -p "$work"
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(date -u +%F), $(git rev-parse --short HEAD)"
for dim in 2d 3d; do
  [ -f "$beds/$dim/bed.data" ] || continue
  if [ "$dim" = 2d ]; then scene=scenes/2d_reference_10000.toml tile=100 steps=${STEPS2D:-300} width=2000.0 intruder=3
  else scene=scenes/3d_reference_50000.toml tile=5 steps=${STEPS3D:-200} width=30.0 intruder=2; fi
  ./build/bench/lammps_comparison "$scene" "$beds/$dim/bed.data" --steps 1 --repeats 1 --crater-only 1 --tile "$tile" \
    --work "$work/$dim" > /dev/null
  count=$(sed -n 's/^\([0-9]*\) atoms$/\1/p' "$work/$dim/start.data")
  # the reference scene on the tiled start: its grains, box width, the data file's intruder
  awk -v n=$((count - 1)) -v w="$width" -v f="$work/$dim/start.data" -v t="$intruder" -v steps="$steps" '
    /^\[/ { section = $0 }
    section == "[grains]" && /^count/ { print "count = " n; next }
    section == "[box]" && /^width/ { print "width = " w; next }
    section == "[bed]" && /^source/ { print "source = \"lammps_data\"\nfile = \"" f "\"\nintruder_type = " t; next }
    section == "[bed]" && /^packing_fraction/ { next }
    section == "[intruder]" && /^(diameter_over_dp|v0_over_va)/ { next }
    /^\[time\]/ { print; print "steps = " steps; next }
    /^\[output\]/ { print; print "energy_csv = false"; next }
    { print }' "$scene" > "$work/$dim/scene.toml"
  echo; echo "$dim: $((count - 1)) grains, $steps steps"
  for ranks in 1 2; do
    out="$work/$dim/run_$ranks"
    launcher=""
    [ "$ranks" -gt 1 ] && launcher="mpirun --allow-run-as-root --oversubscribe -np $ranks"
    OMP_NUM_THREADS=1 $launcher /usr/bin/time -f "peak resident %M kB (process)" build/app/crater run "$work/$dim/scene.toml" \
      -o "$out" -q 2> "$out.err"
    echo "$ranks rank(s): $(grep -c . "$out.err" | tr -d '\n') processes; $(grep 'peak resident' "$out.err" | tr '\n' ';')"
    grep -E '^(memory  |decomposition|summary)' "$out/log.txt"
  done
  cmp -s "$work/$dim/run_1/intruder.csv" "$work/$dim/run_2/intruder.csv" && echo "intruder.csv over 2 ranks: the one-rank file" \
    || echo "intruder.csv over 2 ranks: DIFFERS from the one-rank file"
  # the same bed as a crater checkpoint (the one-rank run's reference.h5), which each rank
  # reads in part, and the intruder placed by the scene as the data file's was
  sed -e 's#^source = "lammps_data"#source = "checkpoint"#' -e "s#^file = .*#file = \"$work/$dim/run_1/reference.h5\"#" \
    -e '/^intruder_type/d' -e 's/^\[intruder\]$/[intruder]\ndiameter_over_dp = 10\nv0_over_va = 0.03/' \
    "$work/$dim/scene.toml" > "$work/$dim/scene_checkpoint.toml"
  out="$work/$dim/run_checkpoint_2"
  OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np 2 /usr/bin/time -f "peak resident %M kB (process)" \
    build/app/crater run "$work/$dim/scene_checkpoint.toml" -o "$out" -q 2> "$out.err"
  echo "2 ranks from the checkpoint: $(grep 'peak resident' "$out.err" | tr '\n' ';')"
  grep -E '^(bed:|memory  |decomposition)' "$out/log.txt"
  cmp -s "$work/$dim/run_1/intruder.csv" "$out/intruder.csv" && echo "intruder.csv: the one-rank file" \
    || echo "intruder.csv: DIFFERS from the one-rank file"
done
