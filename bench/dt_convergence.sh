#!/usr/bin/env bash
# BENCHMARKS.md table 3: run time against error. One bed (the demo's 1000 disks, from its
# LAMMPS data file so every dt starts from the same grains), the same impact at
# V0/V_a = 0.03 with dt = t_col/{10,20,35,50,100,200} against a converged reference at
# t_col/400: F_max, time to peak and penetration depth, their relative errors, and the run
# time. The restitution error of a single grain pair comes from crater info (B measured).
# usage: bash bench/dt_convergence.sh [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-/tmp/crater_dt_convergence}
crater=$PWD/build/app/crater
mkdir -p "$work"
if [ ! -f "$work/bed/bed.data" ]; then
  $crater prepare scenes/demo_2d_1000.toml -o "$work/bed" > "$work/prepare.log" 2>&1
fi
scene_for() {  # $1 = dt_over_tcol
  sed -e '/^\[\[video\]\]/,$d' -e 's/^source = "pour"/source = "lammps_data"\nfile = "bed\/bed.data"/' \
      -e "s/^dt_over_tcol = .*/dt_over_tcol = $1/" -e 's/^hdf5_interval = .*//' -e 's/^vtu_interval = .*//' \
      scenes/demo_2d_1000.toml > "$work/dt_$1.toml"
}
printf '| dt | F_max (N) | error | time to peak (ms) | error | penetration (m) | error | steps/s | run time (s) |\n|---|---|---|---|---|---|---|---|---|\n' > "$work/table.md"
ref=""
for n in 400 200 100 50 35 20 10; do
  f=$(python3 -c "print(1.0/$n)")
  scene_for "$f"
  $crater run "$work/dt_$f.toml" -o "$work/run_$n" -q > /dev/null 2>&1 || true
  row=$(tail -1 "$work/run_$n/summary.csv" 2>/dev/null || echo "")
  if [ -z "$row" ]; then echo "| t_col/$n | run failed: $(cat "$work/run_$n/FAILED" 2>/dev/null) |" >> "$work/table.md"; continue; fi
  [ -z "$ref" ] && ref=$row
  python3 - "$n" "$row" "$ref" "$work/run_$n/log.txt" >> "$work/table.md" <<'PY'
import sys, re
n, row, ref, log = sys.argv[1], sys.argv[2].split(','), sys.argv[3].split(','), sys.argv[4]
f, tp, pen, rt = float(row[4]), float(row[6]), float(row[7]), float(row[10])
fr, tpr, penr = float(ref[4]), float(ref[6]), float(ref[7])
steps = re.search(r'(\d+) steps in', open(log).read())
sps = int(steps.group(1)) / rt if steps else float('nan')
err = lambda a, b: 'reference' if n == '400' else '%+.2e' % ((a - b) / b)
print('| t_col/%s | %.6g | %s | %.4g | %s | %.5g | %s | %.0f | %.1f |' % (n, f, err(f, fr), tp * 1e3, err(tp, tpr), pen, err(pen, penr), sps, rt))
PY
done
cat "$work/table.md"
