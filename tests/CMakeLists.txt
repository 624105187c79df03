# Every ctest carries one label: unit, verification, bad-input, mpi or
# benchmark-smoke (ctest -L <label> runs one group).
include(GoogleTest)

add_executable(meshblend_unit_tests
  unit/main.cc
  unit/test_hybrid_space.cc
  unit/test_elasticity_fesystem.cc
  unit/test_kernel.cc
  unit/test_neighbour_search.cc
  unit/test_shape_function_evaluator.cc
  unit/test_sph_estimate.cc
  unit/test_vci.cc
  unit/test_wave.cc
  )
target_link_libraries(meshblend_unit_tests meshblend GTest::gtest)
deal_ii_setup_target(meshblend_unit_tests)
gtest_discover_tests(meshblend_unit_tests
  PROPERTIES LABELS unit TIMEOUT 300
  DISCOVERY_TIMEOUT 60)
add_subdirectory(reference)
