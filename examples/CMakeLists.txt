# The example programs; each links the meshblend library. Their tests, and
# those of the scenes in scenes/, are registered in tests/ (tests/README.md).
add_executable(sph_vs_mls sph_vs_mls/sph_vs_mls.cc)
target_link_libraries(sph_vs_mls meshblend)
deal_ii_setup_target(sph_vs_mls)

add_executable(collocation_1d collocation_1d/collocation_1d.cc)
target_link_libraries(collocation_1d meshblend)
deal_ii_setup_target(collocation_1d)

# Benchmarks: their own programs, writing CSV.
add_executable(shape_function_throughput benchmarks/shape_function_throughput.cc)
target_link_libraries(shape_function_throughput meshblend)
deal_ii_setup_target(shape_function_throughput)
add_executable(assembly_benchmark benchmarks/assembly_benchmark.cc)
target_link_libraries(assembly_benchmark meshblend)
deal_ii_setup_target(assembly_benchmark)

# Integration schemes: zero-energy modes of the stiffness (integration/).
add_executable(integration_spectrum integration/integration_spectrum.cc)
target_link_libraries(integration_spectrum meshblend)
deal_ii_setup_target(integration_spectrum)

# The stability suite (scenes/stability): the report program runs every
# case of cases.txt.
add_executable(stability_report stability_report/stability_report.cc)
target_link_libraries(stability_report meshblend)
deal_ii_setup_target(stability_report)
add_dependencies(stability_report meshes)
target_compile_definitions(stability_report PRIVATE
  MESHBLEND_STABILITY_CASES="${CMAKE_CURRENT_SOURCE_DIR}/scenes/stability/cases.txt")
