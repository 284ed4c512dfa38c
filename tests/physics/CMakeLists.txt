# Physics validation of the DEM engine: analytic collision results, Chung & Ooi (2011)
# benchmarks, rolling, conservation, the energy ledger, thread-count independence and the
# held grains of bed preparation.
add_library(crater_physics_support STATIC physics_helpers.cpp)
target_link_libraries(crater_physics_support PUBLIC crater_sim)
target_include_directories(crater_physics_support PUBLIC ${CMAKE_SOURCE_DIR})

# One thread by default (physics_helpers.cpp; the threads test sets its own), and idle
# OpenMP threads sleep:
# with the default spin-waiting, the engine's short parallel regions per step run up to
# 40x slower on an oversubscribed machine.
foreach(name hooke_collision hertz_collision chung_ooi rolling conservation energy_ledger threads guards contact_lanes mobile_grains)
  add_executable(test_physics_${name} ${name}_test.cpp)
  target_link_libraries(test_physics_${name} PRIVATE crater_physics_support GTest::gtest_main)
  gtest_discover_tests(test_physics_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()
