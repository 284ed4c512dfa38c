cmake_minimum_required(VERSION 3.20)
# C is enabled as well as C++: Debian's VTK config names MPI::MPI_C.
project(crater VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3")

# -ffp-contract=off: no fused multiply-add, so contact arithmetic rounds exactly
# as LAMMPS's (Debian builds it without FMA); needed for round-off parity.
# -fno-math-errno: sqrt is the instruction alone (no errno branch), so the contact loop
# vectorises; results are the same (sqrt is correctly rounded either way).
# -fno-trapping-math: floating-point operations are taken not to trap (crater never
# unmasks FP exceptions; NaN is caught by tests on the values), so the compiler may work
# out a lane's division or square root that the scalar code only reaches on a branch
# (the Coulomb cap of the contact law) and select it away. Without it GCC if-converts the
# pair loop only with AVX-512's masked instructions: on an AVX2 CPU (AMD EPYC Zen 3,
# alternating runs) the loop stayed scalar and the 2D step was 36% and the 3D step 29%
# slower. Values are unchanged: the same trajectories bit for bit.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno -fno-trapping-math)
option(CRATER_NATIVE "Tune for this CPU (-march=native)" ON)
if(CRATER_NATIVE)
  add_compile_options(-march=native)
else()
  # the lane kernels' vector types (sim/double_lanes.hpp) passed between inlined functions
  # make GCC note that they have another ABI without AVX; no such call crosses a library
  # boundary, so the note concerns nothing
  add_compile_options(-Wno-psabi)
endif()
# The vectorised pair and list loops read the grains' data per entry: with GCC's
# -mtune-ctrl=^use_gather they load it element by element instead of with AVX-512 gather
# instructions, bitwise the same results and measured faster on the development machine
# (AMD EPYC, alternating benchmark runs: 2D -9% on one thread, -16% on two, 3D -3%; there
# an 8-double gather from L1 takes 2.5 ns, its eight loads 1.4 ns). Off for a CPU whose
# gathers are fast.
option(CRATER_EMULATED_GATHERS "Vectorise with element-wise loads instead of gather instructions (GCC, x86)" ON)
if(CRATER_EMULATED_GATHERS)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-mtune-ctrl=^use_gather" CRATER_HAS_TUNE_GATHER)
  if(CRATER_HAS_TUNE_GATHER)
    add_compile_options("-mtune-ctrl=^use_gather")
  endif()
endif()

# Sanitizer builds (scripts/sanitize.sh): -DCRATER_SANITIZE=address,undefined (GCC or
# clang) or thread (clang with its libomp, so that TSan sees OpenMP's synchronisation);
# -DCRATER_FUZZ=ON (clang) builds the libFuzzer harnesses of tests/fuzz instead of the
# suite, with AddressSanitizer and UndefinedBehaviorSanitizer.
set(CRATER_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), e.g. address,undefined")
option(CRATER_FUZZ "Build the libFuzzer harnesses only (clang)" OFF)
if(CRATER_FUZZ)
  set(CRATER_SANITIZE "address,undefined" CACHE STRING "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(CRATER_SANITIZE)
  # every report is an error (no recovery), with frames to read it by
  add_compile_options(-fsanitize=${CRATER_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${CRATER_SANITIZE})
endif()

find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(MPI REQUIRED COMPONENTS C)   # must precede VTK on Debian
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel IOXML RenderingCore RenderingOpenGL2
  RenderingFreeType RenderingAnnotation RenderingContext2D RenderingContextOpenGL2
  ChartsCore ViewsContext2D InteractionStyle IOImage)
find_package(GTest REQUIRED)

include_directories(${CMAKE_SOURCE_DIR})
configure_file(${CMAKE_SOURCE_DIR}/app/version.hpp.in ${CMAKE_BINARY_DIR}/generated/crater_version.hpp)
include_directories(${CMAKE_BINARY_DIR}/generated)

if(CRATER_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(analysis)
add_subdirectory(app)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
