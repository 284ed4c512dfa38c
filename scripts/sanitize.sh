#!/usr/bin/env bash
# The sanitizer builds of crater (docs/reliability.md has what they found and the numbers):
#
#   scripts/sanitize.sh asan    GCC, AddressSanitizer + UndefinedBehaviorSanitizer (every
#                               report an error), the whole test suite, in build-asan/
#   scripts/sanitize.sh tsan    ThreadSanitizer on the threaded engine tests and the fork
#                               guard's, in build-tsan/:
#                               clang with LLVM's OpenMP runtime (libomp) and its Archer
#                               tool, which tells TSan about OpenMP's barriers and locks
#                               (GCC's libgomp is not instrumented: TSan would take its
#                               synchronisation for races)
#   scripts/sanitize.sh         both
#
# Exit status 1 if a test fails or a sanitizer reports anything.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-all}
jobs=$(nproc)
bash scripts/install-deps.sh
unset DISPLAY   # rendering must work with no X server
# (ccache when there is one: the engine's sources take minutes under the sanitizers)
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

if [ "$mode" = asan ] || [ "$mode" = all ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release -DCRATER_SANITIZE=address,undefined "${launcher[@]}" >/dev/null
  cmake --build build-asan --parallel "$jobs"
  # LeakSanitizer: the suppressions name third-party libraries only (tests/fuzz/lsan.supp)
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
  export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  (cd build-asan && ctest --output-on-failure --parallel "$jobs" --timeout 3000) | tee build-asan/ctest.log
  # a report that did not fail its test (in a child process, say) still counts
  if grep -E "ERROR: (Address|Leak|UndefinedBehavior)Sanitizer|runtime error:" build-asan/Testing/Temporary/LastTest.log; then
    echo "sanitize.sh: a sanitizer report (build-asan/Testing/Temporary/LastTest.log)"; exit 1
  fi
fi

if [ "$mode" = tsan ] || [ "$mode" = all ]; then
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCRATER_SANITIZE=thread "${launcher[@]}" >/dev/null
  cmake --build build-tsan --parallel "$jobs" --target test_physics_threads test_fork_guard
  export OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so
  export ARCHER_OPTIONS="verbose=1"
  export TSAN_OPTIONS="halt_on_error=1:ignore_noninstrumented_modules=1:second_deadlock_stack=1"
  # every engine loop goes parallel above 4000 grains: the tests' beds are larger; 2 threads
  build-tsan/tests/physics/test_physics_threads 2>&1 | tee build-tsan/threads.log
  # and the guard that lets a sweep's threads fork a file's probe (sim/fork_guard.hpp)
  build-tsan/tests/test_fork_guard 2>&1 | tee -a build-tsan/threads.log
  if grep -E "WARNING: ThreadSanitizer|ERROR: ThreadSanitizer" build-tsan/threads.log; then
    echo "sanitize.sh: a ThreadSanitizer report (build-tsan/threads.log)"; exit 1
  fi
  grep -q "Archer detected OpenMP application with TSan" build-tsan/threads.log ||
    { echo "sanitize.sh: Archer did not load (OMP_TOOL_LIBRARIES): TSan cannot see OpenMP's synchronisation"; exit 1; }
fi
