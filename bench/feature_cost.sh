#!/usr/bin/env bash
# BENCHMARKS.md table 4: skip what a scene doesn't need. The 2D reference bed (10000
# disks, from its LAMMPS data file so every variant starts from the same grains) hit at
# V0/V_a = 0.03 for 4000 steps (0.145 s), each variant REPEATS times, the variants
# alternating; the median, min and max of the time steps take (the log's "N steps in T s",
# so bed loading and set-up are left out), and each variant's cost against the lean run.
# usage: bash bench/feature_cost.sh [WORK_DIR] [REPEATS] [THREADS]
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-/tmp/crater_feature_cost}
repeats=${2:-5}
threads=${3:-2}
source bench/crater_setup.sh
if [ ! -f "$work/bed/bed.data" ]; then
  $crater prepare scenes/2d_reference_10000.toml -o "$work/bed" > "$work/prepare.log" 2>&1
fi
# the lean scene (base.toml): friction on, no energy ledger, intruder.csv and wall.csv every 100 steps
sed -e 's/^source = "pour"/source = "lammps_data"\nfile = "bed\/bed.data"/' -e '/^pour_mu/d' \
    -e 's/^v0_over_va = 0.03$/v0_over_va = 0.03\nmax_time = 0.145/' scenes/2d_reference_10000.toml > "$work/base.toml"
printf 'energy_csv = false\n' >> "$work/base.toml"
variant() {  # name, then the command that edits base.toml into it
  local name=$1; shift
  "$@" < "$work/base.toml" > "$work/$name.toml"
}
variant lean cat
variant frictionless sed -e 's/^mu = 0.5/mu = 0.0/' -e 's/^k_t_over_k_n = .*/k_t_over_k_n = 0.0/'
variant energy_csv sed -e 's/^energy_csv = false/energy_csv = true/'
variant hdf5_100 sed -e 's/^energy_csv = false/energy_csv = false\nhdf5_interval = 100/'
variant vtu_100 sed -e 's/^energy_csv = false/energy_csv = false\nvtu_interval = 100/'
variant video_100 sh -c 'cat; printf "\n[[video]]\nview = \"force-chains\"\ninterval = 100\n"'
variant video_100_ultrafast sh -c 'cat; printf "\n[[video]]\nview = \"force-chains\"\ninterval = 100\npreset = \"ultrafast\"\n"'
variant video_100_540p sh -c 'cat; printf "\n[[video]]\nview = \"force-chains\"\ninterval = 100\nwidth = 960\nheight = 540\n"'
names="lean frictionless energy_csv hdf5_100 vtu_100 video_100 video_100_ultrafast video_100_540p"
for n in $names; do $crater info "$work/$n.toml" > /dev/null; done   # every variant parses
[ -n "${CHECK_ONLY:-}" ] && exit 0
: > "$work/times.txt"

for r in $(seq "$repeats"); do
  for n in $names; do
    rm -rf "$work/run_$n"
    $crater run "$work/$n.toml" -o "$work/run_$n" -q --threads "$threads" > /dev/null 2>&1 || { echo "$n: run failed: $(cat "$work/run_$n/FAILED" 2>/dev/null)"; exit 1; }
    t=$(grep -o '[0-9]* steps in [0-9.]* s' "$work/run_$n/log.txt" | tail -1)
    echo "$n $t" >> "$work/times.txt"
  done
done
python3 - "$work/times.txt" "$repeats" "$threads" > "$work/table.md" <<'PY'
import sys, statistics
times, repeats, threads = sys.argv[1], sys.argv[2], sys.argv[3]
by = {}
for line in open(times):
    name, steps, _, _, secs, _ = line.split()
    by.setdefault(name, []).append(float(secs) / int(steps) * 1e3)
what = {
    'lean': 'friction and history on, energy ledger off, intruder.csv + wall.csv every 100 steps',
    'frictionless': 'mu = 0 and k_t = 0: the engine without shear history (and so no torques)',
    'energy_csv': '+ energy ledger and energy.csv every 100 steps',
    'hdf5_100': '+ run.h5 frame every 100 steps (deflate 1; the frame needs the ledger)',
    'vtu_100': '+ VTU frame every 100 steps (LZ4; the frame needs the ledger)',
    'video_100': '+ in-situ force-chain video, 1920x1080 frame every 100 steps',
    'video_100_ultrafast': '+ the same 1080p video encoded with preset = "ultrafast"',
    'video_100_540p': '+ in-situ force-chain video, 960x540 frame every 100 steps',
}
lean = statistics.median(by['lean'])
print('| variant | what | ms/step median | min | max | vs lean |')
print('|---|---|---:|---:|---:|---:|')
for name in by:
    v = by[name]
    m = statistics.median(v)
    print('| %s | %s | %.3f | %.3f | %.3f | %+.0f%% |' % (name, what[name], m, min(v), max(v), 100 * (m / lean - 1)))
print()
print('%s repeats, %s threads, 4000 steps of the 2D reference impact (10000 disks) each.' % (repeats, threads))
PY
cat "$work/table.md"
