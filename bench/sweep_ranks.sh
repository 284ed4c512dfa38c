#!/usr/bin/env bash
# A sweep spread over MPI ranks against the same sweep in one process: the demo's 1000-disk
# bed (its [[video]] sections dropped) hit at 8 speeds, REPEATS times each way:
#   serial     one process, one run at a time, one thread       (crater sweep --jobs 1)
#   jobs 2     one process, two runs at a time, one thread each (crater sweep --jobs 2)
#   ranks 2    mpirun -np 2, one thread per rank                (runs handed out by rank 0)
# Prints every wall time and each way's median, and checks that the three sweeps' sweep.csv
# agree but for their run_time column. The bed is prepared once, before the timing.
# usage: bash bench/sweep_ranks.sh [REPEATS] [CRATER]
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
crater=$(realpath "${2:-build/app/crater}")
work=/tmp/crater_sweep_ranks
rm -rf "$work" && mkdir -p "$work"
export CRATER_BED_CACHE=$work/cache OMP_NUM_THREADS=1
sed '/^\[\[video\]\]/,$d' scenes/demo_2d_1000.toml > "$work/scene.toml"
speeds=0.005,0.01,0.015,0.02,0.03,0.04,0.06,0.08
"$crater" prepare "$work/scene.toml" -o "$work/bed" --quiet
mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)
declare -A times
for r in $(seq "$repeats"); do
  for way in serial jobs2 ranks2; do
    case $way in
      serial) cmd=("$crater" sweep "$work/scene.toml" --v0-over-va $speeds -o "$work/$way" --jobs 1) ;;
      jobs2) cmd=("$crater" sweep "$work/scene.toml" --v0-over-va $speeds -o "$work/$way" --jobs 2) ;;
      ranks2) cmd=("${mpi[@]}" "$crater" sweep "$work/scene.toml" --v0-over-va $speeds -o "$work/$way") ;;
    esac
    t0=$(date +%s.%N)
    "${cmd[@]}" > "$work/$way.txt" 2>&1
    t=$(echo "$(date +%s.%N) - $t0" | bc)
    printf '%s run %d: %.2f s\n' "$way" "$r" "$t"
    times[$way]="${times[$way]:-} $t"
  done
done
strip() { awk -F, '{NF--; print}' OFS=, "$1"; }  # sweep.csv without its last column, run_time
for way in jobs2 ranks2; do
  cmp <(strip "$work/serial/sweep.csv") <(strip "$work/$way/sweep.csv") || { echo "$way: sweep.csv differs from serial" >&2; exit 1; }
done
echo "sweep.csv: the three ways agree (run_time aside)"
for way in serial jobs2 ranks2; do
  echo "$way: median $(tr ' ' '\n' <<< "${times[$way]}" | grep . | sort -g | awk '{a[NR] = $1} END {printf "%.2f", a[int((NR + 1) / 2)]}') s ($repeats runs)"
done
