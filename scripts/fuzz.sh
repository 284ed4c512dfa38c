#!/usr/bin/env bash
# libFuzzer runs of the harnesses of tests/fuzz (the readers of files from elsewhere), ONE
# FUZZER AT A TIME (the CPU is shared; docs/reliability.md has the numbers).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     default: 600 s each, every target
#   targets: scene lammps_data lammps_dump run_archive checkpoint
#
# Builds build-fuzz/ (clang, -DCRATER_FUZZ=ON: the readers with AddressSanitizer,
# UndefinedBehaviorSanitizer and libFuzzer's coverage), replays every kept input of
# tests/fuzz/corpus/TARGET, then fuzzes from them for SECONDS; new inputs go to
# build-fuzz/corpus/TARGET (kept between runs), a crash, leak, hang (-timeout 60 s) or
# sanitizer report stops the fuzzer and leaves its input in build-fuzz/findings/TARGET/
# (fix it, then keep the input in tests/fuzz/corpus/TARGET). Exit status 1 on a finding.
# The fuzzer's last lines (inputs run, speed) go to build-fuzz/findings/TARGET.log.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene lammps_data lammps_dump run_archive checkpoint)

bash scripts/install-deps.sh
# (ccache when there is one: the engine's sources take minutes under the sanitizers)
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCRATER_FUZZ=ON "${launcher[@]}" >/dev/null
cmake --build build-fuzz --parallel "$(nproc)"

export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for t in "${targets[@]}"; do
  work=build-fuzz/corpus/$t findings=build-fuzz/findings/$t
  mkdir -p "$work" "$findings"
  echo "fuzz.sh: $t: replaying tests/fuzz/corpus/$t, then fuzzing for $seconds s"
  # (a run of a harness is one process: never two fuzzers at once)
  if ! build-fuzz/tests/fuzz/fuzz_"$t" -runs=0 tests/fuzz/corpus/"$t" >"$findings.log" 2>&1; then
    echo "fuzz.sh: $t: a kept input fails again (see $findings.log)"; status=1; continue
  fi
  if ! build-fuzz/tests/fuzz/fuzz_"$t" "$work" tests/fuzz/corpus/"$t" -max_total_time="$seconds" -timeout=60 \
      -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$findings/" >"$findings.log" 2>&1; then
    echo "fuzz.sh: $t: a finding, in $findings/ (log: $findings.log)"; status=1
  fi
  grep -E "^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)" "$findings.log" | sed "s/^/  $t /"
done
exit $status
