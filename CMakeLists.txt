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
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno)
option(CRATER_NATIVE "Tune for this CPU (-march=native)" ON)
if(CRATER_NATIVE)
  add_compile_options(-march=native)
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

add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(analysis)
add_subdirectory(app)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
