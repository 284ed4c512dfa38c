# Fuzzing the readers of untrusted files (docs/reliability.md). Each fuzz_TARGET.cpp is a
# libFuzzer harness (LLVMFuzzerTestOneInput). With -DCRATER_FUZZ=ON (clang; scripts/fuzz.sh)
# they become fuzzers; in the normal build each is linked with replay_test.cpp into a
# GoogleTest that feeds it every input kept in corpus/TARGET (the inputs that once crashed,
# hung or tripped a sanitizer, and the seeds the fuzzers start from).
set(CRATER_FUZZ_TARGETS scene lammps_data lammps_dump run_archive checkpoint)

if(CRATER_FUZZ)
  # the readers, instrumented, and what they call
  set(S ${CMAKE_SOURCE_DIR})
  add_library(crater_fuzz_readers STATIC
    ${S}/sim/scene_schema.cpp ${S}/sim/scene_parser.cpp ${S}/sim/derived_parameters.cpp ${S}/sim/two_grain_collision.cpp
    ${S}/sim/lammps_data.cpp ${S}/sim/data_file_intruder.cpp ${S}/sim/run_setup.cpp ${S}/sim/fork_guard.cpp
    ${S}/io/hdf5_file.cpp ${S}/io/derived_attributes.cpp ${S}/io/hdf5_archive_source.cpp
    ${S}/io/checkpoint.cpp ${S}/io/chunk_filters.cpp ${S}/io/lammps_dump_file.cpp ${S}/io/lammps_snapshot_source.cpp)
  # The engine only links: run_setup.cpp, which checks a data file's bed against the scene,
  # also makes engines, which no reader runs. Uninstrumented at -O0: under the sanitizers
  # and libFuzzer's coverage engine_2d.cpp and engine_3d.cpp took 13 and 15 min to compile
  # on 2 cores, without them 7 s each.
  add_library(crater_fuzz_engine STATIC ${S}/sim/engine.cpp ${S}/sim/engine_2d.cpp ${S}/sim/engine_3d.cpp ${S}/sim/interrupt.cpp)
  target_compile_options(crater_fuzz_engine PRIVATE -O0 -g0 -fno-sanitize=all)
  target_link_libraries(crater_fuzz_engine PUBLIC OpenMP::OpenMP_CXX)
  find_package(ZLIB REQUIRED)
  target_link_libraries(crater_fuzz_readers PUBLIC tomlplusplus::tomlplusplus HDF5::HDF5 ZLIB::ZLIB crater_fuzz_engine)
endif()

foreach(t ${CRATER_FUZZ_TARGETS})
  if(CRATER_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE crater_fuzz_readers)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(test_fuzz_${t} fuzz_${t}.cpp replay_test.cpp)
    target_link_libraries(test_fuzz_${t} PRIVATE crater_io GTest::gtest_main)
    target_compile_definitions(test_fuzz_${t} PRIVATE CRATER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}")
    gtest_discover_tests(test_fuzz_${t} TEST_PREFIX "${t}." DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
  endif()
endforeach()
