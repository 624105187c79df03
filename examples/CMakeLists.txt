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
add_executable(assembly_benchmark benchmarks/assembly_benchmark.cc)
target_link_libraries(assembly_benchmark meshblend)
deal_ii_setup_target(assembly_benchmark)
add_test(NAME benchmark-smoke.assembly_benchmark
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/expect_outputs.sh
    ${CMAKE_CURRENT_BINARY_DIR}/benchmarks "assembly_benchmark.csv"
    $<TARGET_FILE:assembly_benchmark> --cells 16 --repeats 1
    --csv ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/assembly_benchmark.csv)
set_tests_properties(benchmark-smoke.assembly_benchmark
  PROPERTIES LABELS benchmark-smoke TIMEOUT 300)
# Instruction counts (callgrind) of the shape-function kernel and of a small
# hybrid assembly: regressions show without wall-clock noise.
add_test(NAME benchmark-smoke.instruction_counts
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/instruction_counts.sh
    ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/instruction_counts.csv
    $<TARGET_FILE:shape_function_throughput> $<TARGET_FILE:meshblend_program>
    ${PROJECT_SOURCE_DIR}/tests/data/instruction_count_scene.prm)
set_tests_properties(benchmark-smoke.instruction_counts
  PROPERTIES LABELS benchmark-smoke TIMEOUT 300)

add_executable(diffusion_convergence diffusion_convergence/diffusion_convergence.cc)
target_link_libraries(diffusion_convergence meshblend)
deal_ii_setup_target(diffusion_convergence)
add_dependencies(diffusion_convergence meshes)

# Verification of the diffusion baselines (issue: pure FEM and pure EFG).
# Each entry: test name | arguments. Rates are fitted on the finest three
# levels; tolerances are those of the verification standard (±0.2).
set(_meshes_arg --mesh-dir ${MESHBLEND_MESH_DIR})
# Its verification cases are shipped scenes of the meshblend program now
# (examples/scenes); these runs keep the example program itself tested.
set(_diffusion_cases
  "fem_q1_square|--case square --method fem --degree 1 --levels 4 --expect-l2 2 --expect-h1 1"
  "hybrid_compare_seed_1d|--case seed-1d --compare efg-nitsche,hybrid --degree 1 --levels 4 --min-l2-rate 1.8"
  )
foreach(_entry ${_diffusion_cases})
  string(REPLACE "|" ";" _parts "${_entry}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _args)
  separate_arguments(_args UNIX_COMMAND "${_args}")
  add_test(NAME verification.diffusion.${_name}
    COMMAND diffusion_convergence ${_args} ${_meshes_arg})
  set_tests_properties(verification.diffusion.${_name}
    PROPERTIES LABELS verification TIMEOUT 300)
endforeach()

# Bad input: a non-zero exit and a message naming the problem.
set(_expect_failure ${PROJECT_SOURCE_DIR}/tests/harness/expect_failure.sh)
add_test(NAME bad-input.diffusion.missing_mesh
  COMMAND ${_expect_failure} "mesh file '/nonexistent/square.msh' does not exist"
    $<TARGET_FILE:diffusion_convergence> --case square --mesh-dir /nonexistent)
add_test(NAME bad-input.diffusion.unknown_method
  COMMAND ${_expect_failure} "Unknown --method spectral"
    $<TARGET_FILE:diffusion_convergence> --case square --method spectral ${_meshes_arg})
add_test(NAME bad-input.diffusion.dilation_too_small
  COMMAND ${_expect_failure} "moment matrix cannot be inverted"
    $<TARGET_FILE:diffusion_convergence> --case square --method efg-nitsche
    --degree 2 --dilation 1.2 --levels 1 ${_meshes_arg})
add_test(NAME bad-input.diffusion.truncated_mesh
  COMMAND ${_expect_failure} "is not a readable 2D gmsh"
    $<TARGET_FILE:diffusion_convergence> --case square
    --mesh-file ${PROJECT_SOURCE_DIR}/tests/data/truncated.msh)
add_test(NAME bad-input.diffusion.unknown_boundary_id
  COMMAND ${_expect_failure} "Dirichlet boundary id 4 does not exist"
    $<TARGET_FILE:diffusion_convergence> --case square
    --mesh-file ${MESHBLEND_MESH_DIR}/two_materials.msh)
add_test(NAME bad-input.diffusion.particle_outside_domain
  COMMAND ${_expect_failure} "outside_particles.txt:3: the particle lies outside"
    $<TARGET_FILE:diffusion_convergence> --case square --method efg-nitsche
    --levels 1 --particle-file ${PROJECT_SOURCE_DIR}/tests/data/outside_particles.txt
    ${_meshes_arg})
add_test(NAME bad-input.diffusion.solver_does_not_converge
  COMMAND ${_expect_failure} "cg-amg solver did not converge: after 2 iterations"
    $<TARGET_FILE:diffusion_convergence> --case square --method efg-nitsche
    --levels 5 --solver cg-amg --max-iterations 2 ${_meshes_arg})
add_test(NAME bad-input.diffusion.unwritable_output
  COMMAND ${_expect_failure} "Cannot create the output directory '/proc/meshblend'"
    $<TARGET_FILE:diffusion_convergence> --case square --levels 1
    --output /proc/meshblend ${_meshes_arg})
add_test(NAME bad-input.diffusion.hybrid_dilation_too_small
  COMMAND ${_expect_failure} "cannot be inverted .* transition zone"
    $<TARGET_FILE:diffusion_convergence> --case square --method hybrid
    --dilation 1.8 --initial-refinement 1 --levels 1 ${_meshes_arg})
add_test(NAME bad-input.diffusion.vci_with_multipliers
  COMMAND ${_expect_failure} "VCI is implemented with Dirichlet data imposed as constraints, by penalty or by Nitsche, not with Lagrange multipliers"
    $<TARGET_FILE:diffusion_convergence> --case square --method efg-lagrange
    --vci on --levels 1 ${_meshes_arg})
set_tests_properties(bad-input.diffusion.missing_mesh bad-input.diffusion.unwritable_output
  bad-input.diffusion.vci_with_multipliers
  bad-input.diffusion.hybrid_dilation_too_small
  bad-input.diffusion.unknown_method bad-input.diffusion.dilation_too_small
  bad-input.diffusion.truncated_mesh bad-input.diffusion.unknown_boundary_id
  bad-input.diffusion.particle_outside_domain
  bad-input.diffusion.solver_does_not_converge
  PROPERTIES LABELS bad-input TIMEOUT 120)

add_executable(collocation_1d collocation_1d/collocation_1d.cc)
target_link_libraries(collocation_1d meshblend)
deal_ii_setup_target(collocation_1d)
add_test(NAME verification.collocation_1d
  COMMAND collocation_1d --verify --output ${CMAKE_CURRENT_BINARY_DIR}/collocation_1d_output)
set_tests_properties(verification.collocation_1d
  PROPERTIES LABELS verification TIMEOUT 300)

# The meshblend program's shipped scenes (examples/scenes): each is a
# verification test decided by its own Expectations section.
set(_scene_dir ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
set(_scene_out ${CMAKE_CURRENT_BINARY_DIR}/scenes)
set(_meshblend $<TARGET_FILE:meshblend_program>)
# Every scene file except the main job's (run below as the built-in
# default) and the benchmark (run small as a smoke test).
file(GLOB _scenes RELATIVE ${_scene_dir} CONFIGURE_DEPENDS ${_scene_dir}/*.prm)
list(REMOVE_ITEM _scenes plate_hybrid_fem_efg.prm error_vs_runtime.prm
  locking_square.prm)
string(REPLACE ".prm" "" _scenes "${_scenes}")
foreach(_scene ${_scenes})
  add_test(NAME verification.scene.${_scene}
    COMMAND meshblend_program ${_scene_dir}/${_scene}.prm --quiet
      --output ${_scene_out}/${_scene})
  set_tests_properties(verification.scene.${_scene}
    PROPERTIES LABELS verification TIMEOUT 300)
endforeach()

# The 3D hybrids with RKPM particles: the scenes' own expectations.
foreach(_case "cube_hybrid|hybrid-rkpm" "cube_hybrid_q2|hybrid-rkpm:2")
  string(REPLACE "|" ";" _parts "${_case}")
  list(GET _parts 0 _scene)
  list(GET _parts 1 _method)
  add_test(NAME verification.scene.${_scene}_rkpm
    COMMAND meshblend_program ${_scene_dir}/${_scene}.prm --quiet
      --set "Method/Compare=${_method}"
      --output ${_scene_out}/${_scene}_rkpm)
  set_tests_properties(verification.scene.${_scene}_rkpm
    PROPERTIES LABELS verification TIMEOUT 300)
endforeach()

# The quadratic patch test with the hybrid's particles at the Q2 nodes.
add_test(NAME verification.scene.patch_test_quadratic_vci_lshape_q2_nodes
  COMMAND meshblend_program ${_scene_dir}/patch_test_quadratic_vci_lshape.prm
    --quiet --set Particles/Refinement=1
    --set "Method/Compare=hybrid:2, hybrid-rkpm:2"
    --output ${_scene_out}/patch_test_quadratic_vci_lshape_q2_nodes)
set_tests_properties(verification.scene.patch_test_quadratic_vci_lshape_q2_nodes
  PROPERTIES LABELS verification TIMEOUT 300)

# Probe points from a file: probes.csv is written and u_h matches u there.
add_test(NAME verification.scene.probe_file
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/expect_outputs.sh ${_scene_out}/probe_file
    "probes.csv summary.json"
    ${_meshblend} ${_scene_dir}/square_neumann_reaction.prm --quiet
      --set "Method/Compare=hybrid" --set Mesh/Refinements=3
      --set "Expectations/Min L2 rate=-1" --set "Expectations/Min H1 rate=-1"
      --set "Output/Probe file=${PROJECT_SOURCE_DIR}/tests/data/probe_points_2d.txt"
      --output ${_scene_out}/probe_file)
set_tests_properties(verification.scene.probe_file
  PROPERTIES LABELS verification TIMEOUT 300)

# The quadratic patch test against the Gauss order: with VCI exact at every
# order, without VCI not at any; the errors go to patch_test_quadrature.csv.
add_test(NAME verification.scene.patch_test_quadrature
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/patch_test_quadrature.sh ${_meshblend}
    ${_scene_dir}/patch_test_quadratic_vci_lshape.prm
    ${_scene_out}/patch_test_quadrature "2 4 8 16")
set_tests_properties(verification.scene.patch_test_quadrature
  PROPERTIES LABELS verification TIMEOUT 300)

# MPI: scenes of the verification suite on two ranks give the errors of the
# serial run (gmsh meshes, a curved boundary, 3D, quadratic VCI, CG + AMG,
# elasticity; the elastic benchmarks and the cube on fewer levels than
# their scenes assert rates on, so the rate bounds are off here; waves, whose time
# step comes from the computed critical step, to 1e-8: the round-off of
# some hundred steps reaches 6e-9 of the smallest error, 5e-5).
set(_mpi_compare ${PROJECT_SOURCE_DIR}/tests/harness/mpi_compare.sh ${_meshblend})
foreach(_case
    "hybrid_q1_square%%hybrid_q1_square.prm%%1e-10"
    "efg_nitsche_1_plate%%efg_nitsche_1_plate.prm%%1e-10"
    "cube_fem_and_hybrid%%cube_hybrid.prm%%1e-10%%--set^^Mesh/Refinements=2^^--set^^Expectations/L2 rate=-1^^--set^^Expectations/H1 rate=-1"
    "fem_two_materials%%two_materials.prm%%1e-10"
    "patch_test_quadratic_vci%%patch_test_quadratic_vci_lshape.prm%%1e-10"
    "hybrid_q1_square_cg_amg%%hybrid_q1_square.prm%%1e-6%%--set^^Solver/Type=cg-amg"
    "elasticity_patch_fem%%elasticity_patch_fem.prm%%1e-10"
    "elasticity_patch_quadratic_vci%%elasticity_patch_quadratic_vci.prm%%1e-10"
    "kirsch_plate%%kirsch_plate.prm%%1e-10%%--set^^Mesh/Refinements=3^^--set^^Expectations/Min L2 rate=-1^^--set^^Expectations/Min H1 rate=-1^^--set^^Expectations/Max probe stress error=-1^^--set^^Expectations/Min probe stress rate=-1"
    "timoshenko_beam%%timoshenko_beam.prm%%1e-10%%--set^^Mesh/Refinements=3^^--set^^Expectations/Optimal rates=false^^--set^^Expectations/Max probe error=-1"
    "wave_membrane_square%%wave/membrane_square.prm%%1e-8"
    "wave_string_fixed_free%%wave/string_fixed_free.prm%%1e-8")
  string(REPLACE "%%" ";" _parts "${_case}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _file)
  list(GET _parts 2 _tolerance)
  set(_extra)
  list(LENGTH _parts _n)
  if(_n GREATER 3)
    list(GET _parts 3 _extra)
    string(REPLACE "^^" ";" _extra "${_extra}")
  endif()
  add_test(NAME mpi.${_name}
    COMMAND ${_mpi_compare} ${_scene_dir}/${_file} ${_scene_out}/mpi_${_name}
      2 ${_tolerance} ${_extra})
  set_tests_properties(mpi.${_name} PROPERTIES LABELS mpi TIMEOUT 300
    PROCESSORS 2)
endforeach()
# What is not distributed yet says so and stops, on every rank.
add_test(NAME mpi.wave_smoothing_is_refused
  COMMAND ${_expect_failure} "Conservative smoothing runs on one process"
    mpirun --allow-run-as-root --oversubscribe -np 2 ${_meshblend}
    ${_scene_dir}/wave/string_fixed_free.prm --quiet
    --set "Method/Compare=hybrid-smoothed:1"
    --output ${_scene_out}/mpi_wave_smoothing_is_refused)
set_tests_properties(mpi.wave_smoothing_is_refused PROPERTIES LABELS mpi
  TIMEOUT 120 PROCESSORS 2)
# A failure that one rank finds in its own cells stops every rank, with the
# message, instead of leaving the others waiting.
add_test(NAME mpi.singular_moment_matrix_stops_all_ranks
  COMMAND ${_expect_failure} "moment matrix cannot be inverted"
    mpirun --allow-run-as-root --oversubscribe -np 2 ${_meshblend}
    ${_scene_dir}/stability/irregular_particles.prm --quiet
    --set Method/Dilation=1.2 --set Method/Degree=2
    --output ${_scene_out}/mpi_singular_moment_matrix)
set_tests_properties(mpi.singular_moment_matrix_stops_all_ranks PROPERTIES
  LABELS mpi TIMEOUT 120 PROCESSORS 2)
# Output that runs a program after writing (the gnuplot picture) is done by
# rank 0 alone: two ranks must finish and leave the picture.
add_test(NAME mpi.error_vs_runtime_plot
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/expect_outputs.sh ${_scene_out}/mpi_error_vs_runtime
    "summary.json error_vs_runtime.csv error_vs_runtime.png"
    mpirun --allow-run-as-root --oversubscribe -np 2 ${_meshblend}
    ${_scene_dir}/error_vs_runtime.prm --quiet --set Mesh/Refinements=2
    --set "Output/Timing repeats=1" --set "Method/Compare=fem, hybrid"
    --output ${_scene_out}/mpi_error_vs_runtime)
set_tests_properties(mpi.error_vs_runtime_plot PROPERTIES LABELS mpi
  TIMEOUT 120 PROCESSORS 2)
# The DoF distribution: owned DoFs add up, the meshfree ranks hold ghosts,
# and the meshfree ghost layer is wider than FEM's.
add_test(NAME mpi.ghost_layer
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/mpi_ghost_layer.sh ${_meshblend}
    ${_scene_dir}/hybrid_q1_square.prm ${_scene_out}/mpi_ghost_layer 2)
set_tests_properties(mpi.ghost_layer PROPERTIES LABELS mpi TIMEOUT 120
  PROCESSORS 2)
# Parallel VTU: every rank writes the cells it owns, rank 0 the PVTU record
# that lists the pieces, and the PVD names the records.
set(_pieces)
foreach(_level 0 1)
  list(APPEND _pieces hybrid-q1-mls-1_level${_level}.pvtu
    hybrid-q1-mls-1_level${_level}.0000.vtu
    hybrid-q1-mls-1_level${_level}.0001.vtu)
endforeach()
string(REPLACE ";" " " _pieces "${_pieces}")
add_test(NAME mpi.parallel_vtu_pieces
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/expect_outputs.sh ${_scene_out}/mpi_pvtu
    "summary.json hybrid-q1-mls-1.pvd ${_pieces}"
    mpirun --allow-run-as-root --oversubscribe -np 2 ${_meshblend}
    ${_scene_dir}/hybrid_q1_square.prm --quiet --set Mesh/Refinements=2
    --set "Method/Compare=hybrid:1" --set "Expectations/L2 rate=-1"
    --set "Expectations/H1 rate=-1" --output ${_scene_out}/mpi_pvtu)
set_tests_properties(mpi.parallel_vtu_pieces PROPERTIES LABELS mpi
  TIMEOUT 120 PROCESSORS 2)
# The strong-scaling benchmark, small: two levels on one and two ranks.
add_test(NAME benchmark-smoke.strong_scaling
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/expect_outputs.sh
    ${CMAKE_CURRENT_BINARY_DIR}/benchmarks "strong_scaling.csv"
    ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/strong_scaling.sh ${_meshblend}
    ${_scene_dir}/benchmarks/strong_scaling.prm
    ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/strong_scaling.csv "1 2"
    --set Mesh/Refinements=2)
set_tests_properties(benchmark-smoke.strong_scaling PROPERTIES
  LABELS benchmark-smoke TIMEOUT 300 PROCESSORS 2)
# The solver comparison, small: AMG sweeps 2 and 6, direct MUMPS and KLU.
add_test(NAME benchmark-smoke.solver_settings
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/expect_outputs.sh
    ${CMAKE_CURRENT_BINARY_DIR}/benchmarks "solver_settings.csv"
    ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/solver_settings.sh ${_meshblend}
    ${_scene_dir}/benchmarks/amg_scaling.prm
    ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/solver_settings.csv
    "Solver/AMG smoother sweeps=2;Solver/AMG smoother sweeps=6;Solver/Type=direct&Solver/Direct solver=klu;Solver/Type=direct"
    --set Mesh/Refinements=1)
set_tests_properties(benchmark-smoke.solver_settings PROPERTIES
  LABELS benchmark-smoke TIMEOUT 300)

# The locking study: every method at four Poisson ratios; it must run
# (no solver failure, no non-finite error) and write locking.csv.
add_test(NAME verification.scene.locking_square
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/expect_outputs.sh ${_scene_out}/locking_square
    "locking.csv summary.json"
    ${_meshblend} ${_scene_dir}/locking_square.prm --quiet
      --output ${_scene_out}/locking_square)
set_tests_properties(verification.scene.locking_square
  PROPERTIES LABELS verification TIMEOUT 300)

# The README's main job: `meshblend` without arguments, in a directory of
# its own, must pass its expectations and write the tables and VTU files.
set(_default_dir ${_scene_out}/default)
file(MAKE_DIRECTORY ${_default_dir})
add_test(NAME verification.scene.default
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/expect_outputs.sh ${_default_dir}/output
    "summary.json convergence.csv fem-q1.pvd fem-q1_level3.vtu efg-mls-1-nitsche_level3.vtu hybrid-q1-mls-1_level3.vtu hybrid-q1-mls-1_particles.vtu"
    ${_meshblend} --quiet
  WORKING_DIRECTORY ${_default_dir})
set_tests_properties(verification.scene.default
  PROPERTIES LABELS verification TIMEOUT 300)

# --print-parameters writes a scene that reads back as the same scene, and
# the built-in default scene is the shipped plate_hybrid_fem_efg.prm.
file(GLOB _all_scenes ${_scene_dir}/*.prm ${_scene_dir}/wave/*.prm
  ${_scene_dir}/benchmarks/*.prm)
add_test(NAME verification.scene.print_parameters_round_trip
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/print_parameters_roundtrip.sh
    ${_meshblend} ${_scene_out}/round_trip
    ${_scene_dir}/plate_hybrid_fem_efg.prm ${_all_scenes})
set_tests_properties(verification.scene.print_parameters_round_trip
  PROPERTIES LABELS verification TIMEOUT 300)

# The error-vs-run-time benchmark, small: two levels, two repeats.
add_test(NAME benchmark-smoke.error_vs_runtime
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/expect_outputs.sh
    ${_scene_out}/error_vs_runtime
    "error_vs_runtime.csv error_vs_runtime.png summary.json"
    ${_meshblend} ${_scene_dir}/error_vs_runtime.prm --quiet
      --set Mesh/Refinements=2 --set "Output/Timing repeats=2"
      --output ${_scene_out}/error_vs_runtime)
set_tests_properties(benchmark-smoke.error_vs_runtime
  PROPERTIES LABELS benchmark-smoke TIMEOUT 300)

# The AMG scaling benchmark, small: its first two levels (1.7e4 and 6.6e4
# DoFs) must run and write convergence.csv with iterations and memory.
add_test(NAME benchmark-smoke.amg_scaling
  COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/expect_outputs.sh
    ${_scene_out}/amg_scaling "convergence.csv summary.json"
    ${_meshblend} ${_scene_dir}/benchmarks/amg_scaling.prm --quiet
      --set Mesh/Refinements=2 --output ${_scene_out}/amg_scaling)
set_tests_properties(benchmark-smoke.amg_scaling
  PROPERTIES LABELS benchmark-smoke TIMEOUT 300)

# Bad scene input: a non-zero exit, a message naming the problem, and the
# summary.json of an earlier run left untouched.
set(_keeps ${PROJECT_SOURCE_DIR}/tests/harness/expect_failure_keeps_summary.sh)
set(_bad_scenes
  "unknown_entry%%Line <4> of file <.*scene_unknown_entry.prm>: No entry with name <Refinement level>%%${PROJECT_SOURCE_DIR}/tests/data/scene_unknown_entry.prm"
  "out_of_range%%Mesh/Refinements=99.*does not match the given pattern ..Integer range 1...12%%--set^^Mesh/Refinements=99"
  "unknown_set_entry%%Mesh/Bogus=1.*not yet declared%%--set^^Mesh/Bogus=1"
  "unknown_method%%does not match.*Selection fem\\|fem:1%%--set^^Method/Compare=fem, magic"
  "curves_only_mesh%%square_outline.msh' holds no 2D cells, only lower-dimensional elements%%--set^^Mesh/Mesh file=square_outline.msh"
  "truncated_mesh%%truncated.msh' is not a readable 2D gmsh mesh%%--set^^Mesh/Mesh file=${PROJECT_SOURCE_DIR}/tests/data/truncated.msh"
  "dilation_below_minimum%%moment matrix cannot be inverted%%${_scene_dir}/stability/irregular_particles.prm^^--set^^Method/Dilation=1.2^^--set^^Method/Degree=2"
  "missing_mesh%%mesh file '/nonexistent/plate.msh' does not exist%%--set^^Mesh/Mesh file=/nonexistent/plate.msh"
  "exact_solution_syntax%%Equation/Exact solution = 'sin\\(pi\\*x' is not a valid expression.*Missing parenthesis%%--set^^Equation/Exact solution=sin(pi*x"
  "boundary_id_not_in_mesh%%boundary id 7 is not in the mesh, whose boundary ids are: 1 5%%--set^^Equation/Dirichlet boundary ids=1, 7"
  "negative_diffusion%%Diffusion coefficient is -1.* it must be positive%%--set^^Equation/Diffusion coefficient=-1"
  "nan_diffusion%%Diffusion coefficient is -?nan at .* it must be positive and finite%%--set^^Equation/Diffusion coefficient=sqrt(-1)"
  "probe_outside%%probe point \\(5 5\\) is not inside the mesh%%--set^^Output/Probe points=5, 5"
  "particle_outside_domain%%outside_particles.txt:3: the particle lies outside the domain%%${_scene_dir}/stability/irregular_particles.prm^^--set^^Particles/File=${PROJECT_SOURCE_DIR}/tests/data/outside_particles.txt"
  "solver_does_not_converge%%cg-amg solver did not converge: after 2 iterations%%${_scene_dir}/stability/irregular_particles.prm^^--set^^Solver/Type=cg-amg^^--set^^Solver/Max iterations=2^^--set^^Mesh/Refinements=5"
  "grading_needs_a_box%%Mesh/Grading maps the mesh's bounding box onto itself, so it needs a box domain%%--set^^Mesh/Grading=1"
  "probe_stress_needs_elasticity%%Expectations/Max probe stress error and Min probe stress rate need Problem/Equation = elasticity%%--set^^Output/Probe points=0, 1.5^^--set^^Expectations/Max probe stress error=0.1"
  "vci_with_multipliers%%VCI = true works with Dirichlet data as constraints, penalty or Nitsche, not with 'efg-lagrange'%%--set^^Method/Compare=efg-lagrange^^--set^^Method/VCI=true"
  )
# One bad-input test per entry "name%%regex%%arguments" (arguments joined by
# "^^"): the meshblend program must fail with a message matching regex and
# leave an earlier summary.json in its output directory untouched.
function(meshblend_bad_scene_tests _prefix)
  foreach(_entry ${ARGN})
    string(REPLACE "%%" ";" _parts "${_entry}")
    list(GET _parts 0 _name)
    list(GET _parts 1 _regex)
    list(GET _parts 2 _args)
    string(REPLACE "^^" ";" _args "${_args}")
    add_test(NAME bad-input.${_prefix}.${_name}
      COMMAND ${_keeps} ${_scene_out}/bad_${_prefix}_${_name} "${_regex}"
        ${_meshblend} ${_args} --quiet
        --output ${_scene_out}/bad_${_prefix}_${_name})
    set_tests_properties(bad-input.${_prefix}.${_name}
      PROPERTIES LABELS bad-input TIMEOUT 60)
  endforeach()
endfunction()
meshblend_bad_scene_tests(scene ${_bad_scenes})
# Elasticity: nu = 0.5 is refused with what to do instead.
add_test(NAME bad-input.scene.incompressible_poisson_ratio
  COMMAND ${_keeps} ${_scene_out}/bad_nu
    "Poisson ratio 0.50* must lie in \\(-1, 0.5\\); 0.5 is incompressible"
    ${_meshblend} ${_scene_dir}/timoshenko_beam.prm --set "Elasticity/Poisson ratio=0.5"
      --quiet --output ${_scene_out}/bad_nu)
set_tests_properties(bad-input.scene.incompressible_poisson_ratio
  PROPERTIES LABELS bad-input TIMEOUT 60)
# A failure inside the threaded assembly (here a hybrid whose wide FE band
# leaves one particle in the core of the 4^3 cube) reaches the program's
# handler: the message with "meshblend: error:", exit 2, and the earlier
# summary.json kept, not an abort from a worker thread.
add_test(NAME bad-input.scene.singular_moment_matrix_in_threaded_assembly
  COMMAND ${_keeps} ${_scene_out}/bad_threaded_assembly
    "meshblend: error: The meshfree moment matrix cannot be inverted"
    ${_meshblend} ${_scene_dir}/cube_hybrid.prm --set "Mesh/Initial refinement=1"
      --set Mesh/Refinements=2 --set Method/Compare=hybrid
      --quiet --output ${_scene_out}/bad_threaded_assembly)
set_tests_properties(bad-input.scene.singular_moment_matrix_in_threaded_assembly
  PROPERTIES LABELS bad-input TIMEOUT 60)
file(WRITE ${_scene_out}/a_file "not a directory\n")
add_test(NAME bad-input.scene.unwritable_output
  COMMAND ${_expect_failure}
    "Cannot create the output directory '.*a_file/output': Not a directory"
    ${_meshblend} --quiet --output ${_scene_out}/a_file/output)
set_tests_properties(bad-input.scene.unwritable_output
  PROPERTIES LABELS bad-input TIMEOUT 60)

# The stability suite (examples/scenes/stability): the report program runs
# every case of cases.txt; each case is also a verification test of its own.
add_executable(stability_report stability_report/stability_report.cc)
target_link_libraries(stability_report meshblend)
deal_ii_setup_target(stability_report)
add_dependencies(stability_report meshes)
set(_cases_file ${_scene_dir}/stability/cases.txt)
target_compile_definitions(stability_report PRIVATE
  MESHBLEND_STABILITY_CASES="${_cases_file}")
file(STRINGS ${_cases_file} _case_lines REGEX "^[a-z]")
foreach(_line ${_case_lines})
  string(REGEX REPLACE " *\\|.*" "" _case "${_line}")
  add_test(NAME verification.stability.${_case}
    COMMAND stability_report --case ${_case}
      --output ${CMAKE_CURRENT_BINARY_DIR}/stability)
  set_tests_properties(verification.stability.${_case}
    PROPERTIES LABELS verification TIMEOUT 300)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_cases_file})

# Waves (examples/scenes/wave): each scene is a verification test of its
# own, except the run above the critical step, which must stop.
set(_wave_dir ${_scene_dir}/wave)
file(GLOB _wave_scenes RELATIVE ${_wave_dir} CONFIGURE_DEPENDS ${_wave_dir}/*.prm)
list(REMOVE_ITEM _wave_scenes string_unstable_at_1.1_critical.prm)
string(REPLACE ".prm" "" _wave_scenes "${_wave_scenes}")
foreach(_scene ${_wave_scenes})
  add_test(NAME verification.wave.${_scene}
    COMMAND meshblend_program ${_wave_dir}/${_scene}.prm --quiet
      --output ${_scene_out}/wave_${_scene})
  set_tests_properties(verification.wave.${_scene}
    PROPERTIES LABELS verification TIMEOUT 300)
endforeach()
# Collocation is not symmetric and has no exact invariant: its nodal energy
# holds within 1e-3 at 0.9 x critical for a smooth start (the mixed start
# of the scene makes it oscillate by 5%; see the scene).
add_test(NAME verification.wave.string_energy_collocation_smooth_start
  COMMAND meshblend_program ${_wave_dir}/string_energy_at_0.9_critical.prm
    --quiet --set "Method/Compare=collocation:2"
    --set "Wave/Initial displacement=sin(pi*x)"
    --output ${_scene_out}/wave_energy_collocation)
set_tests_properties(verification.wave.string_energy_collocation_smooth_start
  PROPERTIES LABELS verification TIMEOUT 300)
# At 1.1 x critical every discretization is caught and stopped, and keeps
# the energy history up to the stop.
foreach(_case "fem:1|fem-q1" "hybrid:1|hybrid-q1-mls-1"
    "hybrid:2|hybrid-q2-mls-2" "collocation:2|collocation-2")
  string(REPLACE "|" ";" _parts "${_case}")
  list(GET _parts 0 _method)
  list(GET _parts 1 _label)
  string(REPLACE ":" "_" _name "${_method}")
  add_test(NAME verification.wave.unstable_at_1.1_critical_${_name}
    COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/expect_failure_writes.sh
      "The run of ${_label} is unstable: at t = .* the total energy has grown to"
      ${_scene_out}/wave_unstable_${_name}/energy_${_label}.csv
      ${_meshblend} ${_wave_dir}/string_unstable_at_1.1_critical.prm --quiet
      --set "Method/Compare=${_method}"
      --output ${_scene_out}/wave_unstable_${_name})
  set_tests_properties(verification.wave.unstable_at_1.1_critical_${_name}
    PROPERTIES LABELS verification TIMEOUT 300)
endforeach()
set(_bad_waves
  "step_above_critical%%Unstable time step: the time step .* of fem-q1 on level 0 is above its critical step .* set Wave/Allow unstable = true%%${_wave_dir}/string_unstable_at_1.1_critical.prm^^--set^^Wave/Allow unstable=false"
  "seed_smooth_step%%Unstable time step: the time step 0.00025 \\(Wave/Time step\\) of collocation-2 on level 0 is above its critical step%%${_wave_dir}/seed_string_smooth.prm^^--set^^Wave/Time step=2.5e-4"
  "efg_method%%'efg-nitsche' cannot hold a fixed boundary exactly%%${_wave_dir}/string_time_convergence.prm^^--set^^Method/Compare=efg-nitsche"
  "collocation_in_2d%%collocation is the 1D string%%${_wave_dir}/membrane_square.prm^^--set^^Method/Compare=collocation:2"
  "collocation_degree_1%%collocation is the 1D string with MLS of degree 2%%${_wave_dir}/string_time_convergence.prm^^--set^^Method/Compare=collocation:1"
  "wave_speed%%Wave/Wave speed must be positive%%${_wave_dir}/string_time_convergence.prm^^--set^^Wave/Wave speed=0"
  "nonzero_fixed_data%%Waves hold their fixed parts at u = 0%%${_wave_dir}/string_time_convergence.prm^^--set^^Equation/Dirichlet data=1"
  "lumped_mass_nonpositive%%The lumped mass of DoF [0-9]+ of the space 'hybrid-q2-mls-2' is -.*Use Wave/Mass = consistent%%${_wave_dir}/membrane_square.prm^^--set^^Wave/Mass=lumped^^--set^^Method/Compare=hybrid:2^^--set^^Mesh/Refinements=1^^--set^^Expectations/Min L2 rate=-1"
  "initial_data_syntax%%Wave/Initial velocity = 'sin\\(x' is not a valid expression in x,t%%${_wave_dir}/string_time_convergence.prm^^--set^^Wave/Initial velocity=sin(x"
  )
meshblend_bad_scene_tests(wave ${_bad_waves})
