# meshblend: a deal.II finite-element band at essential boundaries blended with
# interior EFG/RKPM particles in one Trilinos system.
cmake_minimum_required(VERSION 3.16)

find_package(deal.II 9.4 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})

# Release by default: the users time these runs. deal.II's macro would pick Debug.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()
deal_ii_initialize_cached_variables()
project(meshblend LANGUAGES CXX)
# Debian's deal.II passes -g in its Release flags, which deal_ii_setup_target
# gives every target. Without debug information a unit compiles in a fifth
# less time and its object is 17x smaller (scene_runner.cc: 17.0 s and
# 0.8 MB against 21.6 s and 13.7 MB); symbols remain for profilers and
# callgrind. BUILD_TYPE=Debug keeps -g.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  foreach(_flags DEAL_II_CXX_FLAGS DEAL_II_CXX_FLAGS_RELEASE)
    string(REGEX REPLACE "(^| )-g( |$)" " " ${_flags} "${${_flags}}")
  endforeach()
endif()

foreach(_feature DEAL_II_WITH_TRILINOS DEAL_II_WITH_MPI)
  if(NOT ${_feature})
    message(FATAL_ERROR "meshblend needs a deal.II built with ${_feature}.")
  endif()
endforeach()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_program(GMSH_EXECUTABLE gmsh REQUIRED)
find_program(GNUPLOT_EXECUTABLE gnuplot)

set(MESHBLEND_SOURCES
  source/app/diffusion_equation.cc
  source/app/elasticity_equation.cc
  source/app/equations.cc
  source/app/expectation_parameters.cc
  source/app/expressions.cc
  source/app/method_parameters.cc
  source/app/methods.cc
  source/app/output_parameters.cc
  source/app/postprocessors.cc
  source/app/scene.cc
  source/app/unused_entries.cc
  source/app/method_comparison.cc
  source/app/default_scene.cc
  source/app/scene_level_output.cc
  source/app/scene_mesh.cc
  source/app/scene_results.cc
  source/app/scene_runner.cc
  source/app/space_factory.cc
  source/app/steady_expectations.cc
  source/app/steady_output.cc
  source/app/summary_json.cc
  source/app/wave_discretization.cc
  source/app/wave_output.cc
  source/app/wave_runner.cc
  source/boundary/dirichlet_method.cc
  source/boundary/face_multipliers.cc
  source/boundary/face_terms.cc
  source/boundary/projected_flux_penalty.cc
  source/boundary/weak_dirichlet_settings.cc
  source/io/atomic_file.cc
  source/io/error_message.cc
  source/io/gnuplot.cc
  source/io/json.cc
  source/io/memory.cc
  source/io/mesh_parameters.cc
  source/io/mesh_reader.cc
  source/io/parameters.cc
  source/io/progress.cc
  source/linear_algebra/compensated_residual.cc
  source/linear_algebra/dof_distribution.cc
  source/linear_algebra/linear_solver.cc
  source/base/cells_holding.cc
  source/linear_algebra/local_constraints.cc
  source/linear_algebra/local_to_global.cc
  source/linear_algebra/partition_by_cost.cc
  source/linear_algebra/checkerboard_quotient.cc
  source/linear_algebra/sum_over_holders.cc
  source/meshfree/batched_products.cc
  source/meshfree/exceptions.cc
  source/meshfree/kernel.cc
  source/meshfree/neighbour_search.cc
  source/meshfree/particle_cloud.cc
  source/meshfree/polynomial_basis.cc
  source/meshfree/shape_function_evaluator.cc
  source/meshfree/shape_function_evaluator_batched.cc
  source/meshfree/sph_estimate.cc
  source/physics/augmented_lagrangian.cc
  source/physics/cell_integration.cc
  source/physics/collocation_1d.cc
  source/physics/collocation_wave_1d.cc
  source/physics/diffusion_parameters.cc
  source/physics/dilatation_projection.cc
  source/physics/projected_nitsche.cc
  source/physics/dilatation_patches.cc
  source/physics/incompatible_modes.cc
  source/physics/nodal_volumes.cc
  source/physics/diffusion_problem.cc
  source/physics/elasticity_parameters.cc
  source/physics/elastic_least_squares.cc
  source/physics/elasticity_faces.cc
  source/physics/elasticity_problem.cc
  source/physics/error_integrator.cc
  source/physics/solve_results.cc
  source/physics/point_couplings.cc
  source/physics/steady_problem.cc
  source/physics/steady_settings.cc
  source/physics/variationally_consistent_integration.cc
  source/physics/wave_parameters.cc
  source/physics/wave_problem.cc
  source/postprocess/convergence_rate.cc
  source/postprocess/oscillation.cc
  source/postprocess/particle_output.cc
  source/postprocess/solution_output.cc
  source/spaces/approximation_space.cc
  source/spaces/distributed_particles.cc
  source/spaces/checkerboard.cc
  source/spaces/efg_space.cc
  source/spaces/fe_space.cc
  source/spaces/hybrid_distributed.cc
  source/spaces/hybrid_space.cc
  source/spaces/hybrid_settings.cc
  source/spaces/hybrid_zones.cc
  source/spaces/kept_shape_data.cc
  source/spaces/particle_layout.cc
  source/spaces/particle_file.cc
  source/spaces/vertex_particles.cc
  source/time/critical_time_step.cc
  source/time/leap_frog.cc
  source/time/semi_discrete_wave.cc
  )

add_library(meshblend ${MESHBLEND_SOURCES})
target_include_directories(meshblend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meshblend Eigen3::Eigen)
deal_ii_setup_target(meshblend)
# The deal.II and Trilinos headers most units include, parsed once: the
# heaviest units compile in about half the time (scene_runner.cc 9.0 s
# against 17.1 s, diffusion_problem.cc 9.0 s against 15.0 s).
target_precompile_headers(meshblend PRIVATE
  <deal.II/base/function.h> <deal.II/base/mpi.h>
  <deal.II/base/parameter_handler.h> <deal.II/base/quadrature_lib.h>
  <deal.II/base/timer.h> <deal.II/dofs/dof_handler.h>
  <deal.II/fe/fe_values.h> <deal.II/grid/grid_tools.h> <deal.II/grid/tria.h>
  <deal.II/lac/affine_constraints.h> <deal.II/lac/full_matrix.h>
  <deal.II/lac/trilinos_sparse_matrix.h> <deal.II/lac/trilinos_vector.h>)
# Where scenes find the gmsh meshes generated from meshes/*.geo, and the
# gnuplot that draws error_vs_runtime.png.
set(MESHBLEND_MESH_DIR ${CMAKE_BINARY_DIR}/meshes)
# The shape functions are most of every meshfree run's time. The
# evaluator's loops (source/meshfree/shape_function_evaluator*.cc) vectorize
# at -O3 once sqrt need not set errno and selects may run both sides (no FP
# traps are used anywhere); contraction into FMAs stays off. Those units use
# Eigen, whose reductions follow the vector width, so they keep the
# baseline instruction set unless MESHBLEND_NATIVE_SHAPE_FUNCTIONS asks for
# the build machine's (-march=native; deal.II's VectorizedArray width is
# fixed by its own build, so no layout shared with other units changes).
option(MESHBLEND_NATIVE_SHAPE_FUNCTIONS
  "Compile the shape-function evaluator for the build machine's vector width" OFF)
set(_shape_function_options -O3 -fno-math-errno -fno-trapping-math -ffp-contract=off)
if(MESHBLEND_NATIVE_SHAPE_FUNCTIONS)
  list(APPEND _shape_function_options -march=native)
endif()
# (Their flags differ from the precompiled header's, so they parse their own.)
set_source_files_properties(source/meshfree/shape_function_evaluator.cc
  source/meshfree/shape_function_evaluator_batched.cc PROPERTIES
  COMPILE_OPTIONS "${_shape_function_options}"
  SKIP_PRECOMPILE_HEADERS ON)
# The cell-batched kernels (source/meshfree/batched_products.cc: weights,
# moment sums, combination) include neither deal.II nor Eigen and never
# reorder a sum, so the vector width changes no result there, not a bit;
# they take the build machine's by default. Turn MESHBLEND_NATIVE_PRODUCTS
# off when the build machine is not the one that runs (a cluster's login
# node with other processors than its compute nodes).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native MESHBLEND_HAVE_MARCH_NATIVE)
option(MESHBLEND_NATIVE_PRODUCTS
  "Compile the cell-batched shape-function kernels for the build machine's vector width"
  ${MESHBLEND_HAVE_MARCH_NATIVE})
# AVX-512 is left out by default: valgrind, which counts the instructions
# (benchmark-smoke.instruction_counts), cannot run it. Set this empty to
# take it (examples/benchmarks/README.md has both throughputs).
# (x86 only: other processors take -march=native alone.)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set(_product_extra_default "-mno-avx512f")
else()
  set(_product_extra_default "")
endif()
set(MESHBLEND_PRODUCTS_EXTRA_FLAGS "${_product_extra_default}" CACHE STRING
  "Flags after -march=native for the cell-batched kernels")
set(_product_options -O3 -fno-math-errno -fno-trapping-math -ffp-contract=off)
if(MESHBLEND_NATIVE_PRODUCTS)
  list(APPEND _product_options -march=native ${MESHBLEND_PRODUCTS_EXTRA_FLAGS})
endif()
set_source_files_properties(source/meshfree/batched_products.cc
  PROPERTIES COMPILE_OPTIONS "${_product_options}"
  SKIP_PRECOMPILE_HEADERS ON)

set_source_files_properties(source/app/scene_mesh.cc source/app/steady_output.cc source/app/wave_output.cc PROPERTIES
  COMPILE_DEFINITIONS
  "MESHBLEND_DEFAULT_MESH_DIR=\"${MESHBLEND_MESH_DIR}\";MESHBLEND_GNUPLOT=\"${GNUPLOT_EXECUTABLE}\"")

# The program users run: meshblend [SCENE.prm] (build/meshblend).
add_executable(meshblend_program source/programs/meshblend.cc)
set_target_properties(meshblend_program PROPERTIES OUTPUT_NAME meshblend)
target_link_libraries(meshblend_program meshblend)
deal_ii_setup_target(meshblend_program)

enable_testing()
add_subdirectory(meshes)
add_subdirectory(examples)
add_subdirectory(tests)
add_dependencies(meshblend_program meshes)
