#!/usr/bin/env bash
# docs/beds.md's table and BENCHMARKS.md's bed-preparation cost: the reference beds at the
# study's parameters, each prepared from scratch (an empty bed cache) by `crater prepare`,
# with their reports (bed_report.csv / beds.csv) and wall and CPU times.
# usage: [THREADS=N] bash bench/bed_preparation.sh [WORK_DIR] [BED ...]
#   BED: 2d_10000 (seeds 1-3), 2d_40000, 3d_50000 (seeds 1-3), 3d_250000; default all four.
#   THREADS: crater prepare --threads (default: OpenMP's, one per core).
#   SEEDS: the seeds of 2d_10000 and 3d_50000 (default 1-3; "2" or "2-3").
#   REPORT_ONLY=1: prepare nothing, only write the tables from the beds already in WORK_DIR.
#   CRATER: the crater binary (default build/app/crater).
# Writes WORK_DIR/table.md (the beds, one row each) and WORK_DIR/cost.md (time against N).
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-/tmp/crater_beds}
shift || true
beds=("$@")
[ ${#beds[@]} -eq 0 ] && beds=(2d_10000 2d_40000 3d_50000 3d_250000)
crater=${CRATER:-$PWD/build/app/crater}   # CRATER: another build of crater
mkdir -p "$work"
for bed in "${beds[@]}"; do
  case $bed in
    2d_10000) scene=scenes/2d_reference_10000.toml; seeds=${SEEDS:-1-3} ;;
    2d_40000) scene=scenes/2d_reference_40000.toml; seeds=1 ;;
    3d_50000) scene=scenes/3d_reference_50000.toml; seeds=${SEEDS:-1-3} ;;
    3d_250000) scene=scenes/3d_reference_250000.toml; seeds=1 ;;
    *) echo "unknown bed '$bed': 2d_10000, 2d_40000, 3d_50000 or 3d_250000" >&2; exit 2 ;;
  esac
  [ -n "${REPORT_ONLY:-}" ] && continue
  rm -rf "$work/$bed"
  # one seed at a time, each timed on its own
  for seed in $(python3 -c "a,b=('$seeds'+'-$seeds').split('-')[:2]; print(*range(int(a),int(b)+1))"); do
    out="$work/$bed/seed-$seed"
    mkdir -p "$out"
    /usr/bin/time -f '%e %U %S %M' -o "$out.time" \
      env CRATER_BED_CACHE="$work/$bed/cache" "$crater" prepare "$scene" --seeds "$seed" -o "$out" --quiet \
      ${THREADS:+--threads "$THREADS"} > /dev/null 2>&1 || true
  done
done
python3 - "$work" "${beds[@]}" <<'PY'
import csv, glob, os, sys
work, beds = sys.argv[1], sys.argv[2:]
rows, cost = [], {}
for bed in beds:
    for t in sorted(glob.glob(f"{work}/{bed}/seed-*.time")):
        d = t[:-5]
        times = open(t).read().split()
        reports = glob.glob(f"{d}/beds.csv")
        if len(times) < 4:  # the timed process was stopped from outside
            rows.append(f"| {bed} | {os.path.basename(d)} | stopped before the end: see {d} | | | | | | | | | |")
            continue
        wall, user, sys_, rss = times[-4:]
        if not reports:
            rows.append(f"| {bed} | {os.path.basename(d)} | failed: see {d} | | | | | | | | | |")
            continue
        r = list(csv.DictReader(open(reports[0])))[0]
        rows.append("| {} | {} | {:.1f} | {:.4f} | {:.3f} | {:.3f} | {:.1f} | {:.2g} | {:.2g} | {:.2g} | {:.2g} | {:.0f} s ({:.0f} s CPU) |".format(
            bed, r["seed"], float(r["height_over_dp"]), float(r["packing_fraction"]), float(r["coordination"]), float(r["a_n"]),
            float(r["theta_f_deg"]), float(r["mean_force_ratio"]), float(r["largest_force_ratio"]), float(r["mean_torque_ratio"]),
            float(r["largest_check_move_over_dp"]), float(wall), float(user) + float(sys_)))
        cost.setdefault(bed, []).append((int(r["grains"]), float(wall), float(user) + float(sys_), int(r["steps"]), int(rss)))
with open(f"{work}/table.md", "w") as f:
    f.write("| bed | seed | height (D_p) | packing fraction | coordination | a_n | theta_f (deg) | mean \\|F\\|/(m g) | largest \\|F\\|/(m g) | mean \\|tau\\|/(r m g) | check: largest move (D_p) | wall time |\n")
    f.write("|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    f.write("\n".join(rows) + "\n")
with open(f"{work}/cost.md", "w") as f:
    f.write("| bed | grains | wall time (median of seeds) | CPU time | steps | wall time per grain | peak memory |\n|---|---|---|---|---|---|---|\n")
    for bed, c in cost.items():
        c.sort(key=lambda x: x[1])
        n, wall, cpu, steps, rss = c[len(c) // 2]
        f.write(f"| {bed} | {n} | {wall:.0f} s | {cpu:.0f} s | {steps} | {1e3 * wall / n:.2f} ms | {rss / 1024:.0f} MiB |\n")
print(open(f"{work}/table.md").read())
print(open(f"{work}/cost.md").read())
PY
