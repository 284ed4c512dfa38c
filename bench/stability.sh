#!/usr/bin/env bash
# BENCHMARKS.md table 5: numerical stability under stress, on the demo bed (1000 disks,
# from its LAMMPS data file), impact at V0/V_a = 0.03 unless varied:
#   a. impact speed V0/V_a = 0.03 .. 1.0 at the default guard (max_overlap 0.5);
#   b. time step from 0.05 to 1.5 times Verlet's single-pair limit dt_s = 2/omega;
#   c. energy drift with no dissipation (e = 1, mu = 0, k_t = 0) over 1e6 steps, after an
#      impact at V0/V_a = 0.003.
# For each run: how it ended (ran, or the guard's one-line message), and whether any
# series holds a NaN or Inf. The overlap statistics against V0/V_a at the raised guard are
# the campaign's (bench/study, docs/REPRODUCTION.md).
# usage: bash bench/stability.sh [WORK_DIR] [DRIFT_STEPS]
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-/tmp/crater_stability}
drift_steps=${2:-1000000}
source bench/crater_setup.sh
if [ ! -f "$work/bed/bed.data" ]; then
  $crater prepare scenes/demo_2d_1000.toml -o "$work/bed" > "$work/prepare.log" 2>&1
fi
base() {  # the demo scene from the data file, no frames or videos, stopped at $1 s
  sed -e '/^\[\[video\]\]/,$d' -e 's/^hdf5_interval = .*//' -e 's/^vtu_interval = .*//' \
      -e 's/^source = "pour"/source = "lammps_data"\nfile = "bed\/bed.data"/' \
      -e "s/^max_time = .*/max_time = $1/" scenes/demo_2d_1000.toml
}
nan_check() { if grep -qil 'nan\|inf' "$1"/*.csv 2>/dev/null; then echo "NaN/Inf in the series"; else echo "no NaN/Inf"; fi; }
outcome() {  # run dir
  if [ -f "$1/FAILED" ]; then echo "stopped: $(head -c 300 "$1/FAILED" | tr '\n' ' ')"; else echo "ran to the limit"; fi
}

# a. speeds
base 0.3 > "$work/speeds.toml"
{
  echo "| V0/V_a | outcome | largest overlap / D | F_max (N) | series |"
  echo "|---|---|---|---|---|"
  for s in 0.03 0.06 0.12 0.25 0.5 1.0; do
    sed "s/^v0_over_va = .*/v0_over_va = $s/" "$work/speeds.toml" > "$work/speed_$s.toml"
    rm -rf "$work/speed_$s"
    $crater run "$work/speed_$s.toml" -o "$work/speed_$s" -q > /dev/null 2>&1 || true
    ov=$(grep -o 'largest overlap [0-9.e+-]* D' "$work/speed_$s/log.txt" | tail -1 | awk '{print $3}' || true)
    fm=$(tail -1 "$work/speed_$s/summary.csv" 2>/dev/null | cut -d, -f5 || true)
    echo "| $s | $(outcome "$work/speed_$s") | ${ov:--} | ${fm:--} | $(nan_check "$work/speed_$s") |"
  done
} > "$work/table_speed.md"

# b. time steps, as fractions of dt_s (crater info prints the stable limit)
dts=$($crater info "$work/speeds.toml" | sed -n 's/.*stable limit \([0-9.e+-]*\) s.*/\1/p' | head -1)
{
  echo "dt_s = $dts s (2/omega of the smallest pair)"
  echo
  echo "| dt / dt_s | dt (s) | outcome | largest overlap / D | F_max (N) | energy closure | series |"
  echo "|---|---|---|---|---|---|---|"
  for f in 0.05 0.2 0.4 0.6 0.8 1.0 1.5; do
    dt=$(python3 -c "print($f * $dts)")
    sed -e "s/^dt_over_tcol = .*/dt = $dt\nallow_unstable = true/" "$work/speeds.toml" > "$work/dt_$f.toml"
    rm -rf "$work/dt_$f"
    $crater run "$work/dt_$f.toml" -o "$work/dt_$f" -q > /dev/null 2>&1 || true
    ov=$(grep -o 'largest overlap [0-9.e+-]* D' "$work/dt_$f/log.txt" | tail -1 | awk '{print $3}' || true)
    fm=$(tail -1 "$work/dt_$f/summary.csv" 2>/dev/null | cut -d, -f5 || true)
    cl=$(python3 - "$work/dt_$f/energy.csv" <<'PY'
import csv, sys
try:
    r = list(csv.DictReader(open(sys.argv[1])))
    if len(r) < 2:
        raise ValueError('only the launch row')
    t0 = float(r[0]['total'])
    print('%.2e' % max(abs(float(x['total']) - t0) / abs(t0) for x in r))
except Exception:
    print('-')
PY
)
    echo "| $f | $dt | $(outcome "$work/dt_$f") | ${ov:--} | ${fm:--} | $cl | $(nan_check "$work/dt_$f") |"
  done
} > "$work/table_dt.md"

# c. energy drift without dissipation
dt=$($crater info "$work/speeds.toml" | sed -n 's/^dt  *\([0-9.e+-]*\) s.*/\1/p' | head -1)
tmax=$(python3 -c "print($drift_steps * $dt)")
# a gentle impact (V0/V_a = 0.003, 3.7 m/s): with e = 1 nothing damps the grains it throws
# up, and at 0.03 one left the 100 m box after 39446 steps
base "$tmax" | sed -e 's/^restitution = .*/restitution = 1.0/' -e 's/^mu = .*/mu = 0.0/' -e 's/^k_t_over_k_n = .*/k_t_over_k_n = 0.0/' \
  -e 's/^v0_over_va = .*/v0_over_va = 0.003/' \
  -e 's/^interval = 50$/interval = 10000/' -e 's/^rest_speed = .*//' > "$work/drift.toml"
grep -q '^rest_speed' "$work/drift.toml" || sed -i 's/^v0_over_va = \(.*\)/v0_over_va = \1\nrest_speed = 1e-12/' "$work/drift.toml"
rm -rf "$work/drift"
t0=$SECONDS
$crater run "$work/drift.toml" -o "$work/drift" -q > /dev/null 2>&1 || true
python3 - "$work/drift/energy.csv" "$drift_steps" "$((SECONDS - t0))" "$(outcome "$work/drift")" > "$work/table_drift.md" <<'PY'
import csv, sys
r = list(csv.DictReader(open(sys.argv[1])))
phys = lambda x: sum(float(x[k]) for k in ('kinetic_translation', 'kinetic_rotation', 'gravitational', 'elastic_normal', 'elastic_tangential'))
shadow = lambda x: phys(x) + float(x['verlet_kinetic_correction'])
e0, s0 = phys(r[0]), shadow(r[0])
print('| steps | outcome | max drift of K + U | final drift of K + U | max drift of K + U + Verlet correction | final | ledger closure (max) | wall time (s) |')
print('|---|---|---|---|---|---|---|---|')
md = max(abs(phys(x) - e0) / abs(e0) for x in r)
ms = max(abs(shadow(x) - s0) / abs(s0) for x in r)
cl = max(abs(float(x['total']) - float(r[0]['total'])) / abs(float(r[0]['total'])) for x in r)
print('| %s (%s rows) | %s | %.2e | %+.2e | %.2e | %+.2e | %.2e | %s |' % (r[-1]['step'], len(r), sys.argv[4], md, (phys(r[-1]) - e0) / abs(e0), ms,
      (shadow(r[-1]) - s0) / abs(s0), cl, sys.argv[3]))
PY
cat "$work/table_speed.md" "$work/table_dt.md" "$work/table_drift.md"
