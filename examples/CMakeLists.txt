# Example programs: each links the meshblend library and is run by ctest.
add_executable(sph_vs_mls sph_vs_mls/sph_vs_mls.cc)
target_link_libraries(sph_vs_mls meshblend)
deal_ii_setup_target(sph_vs_mls)
foreach(_degree 1 2)
  add_test(NAME verification.sph_vs_mls.degree${_degree}
    COMMAND sph_vs_mls --verify --degree ${_degree}
      --output ${CMAKE_CURRENT_BINARY_DIR}/sph_vs_mls_degree${_degree})
  set_tests_properties(verification.sph_vs_mls.degree${_degree}
    PROPERTIES LABELS verification TIMEOUT 300)
endforeach()

# Benchmarks: their own programs, writing CSV; the smoke tests only run them
# small and check that they finish and write their file (never a time).
add_executable(shape_function_throughput benchmarks/shape_function_throughput.cc)
target_link_libraries(shape_function_throughput meshblend)
deal_ii_setup_target(shape_function_throughput)
add_test(NAME benchmark-smoke.shape_function_throughput
  COMMAND shape_function_throughput --cells 8
    --csv ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/shape_function_throughput.csv)
set_tests_properties(benchmark-smoke.shape_function_throughput
  PROPERTIES LABELS benchmark-smoke TIMEOUT 300)
