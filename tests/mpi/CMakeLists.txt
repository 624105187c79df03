# MPI: runs on two ranks (the distributed cases on two or three). Each test
# holds PROCESSORS 2, so that ctest -j does not oversubscribe the machine.
set(_scenes ${MESHBLEND_SCENES})
set(_out ${MESHBLEND_SCENE_OUT})
set(_mpirun mpirun --allow-run-as-root --oversubscribe -np 2)

# Serial against parallel: the cases of cases.txt, on two and on three
# ranks.
meshblend_read_cases(${CMAKE_CURRENT_SOURCE_DIR}/cases.txt _cases)
foreach(_line ${_cases})
  meshblend_case_fields("${_line}" 4 _field)
  meshblend_case_scene("${_field1}" _scene ${CMAKE_CURRENT_SOURCE_DIR})
  meshblend_case_arguments("${_field3}" _arguments ${CMAKE_CURRENT_SOURCE_DIR})
  meshblend_test(NAME mpi.${_field0} LABEL mpi TIMEOUT 300 PROCESSORS 2
    COMMAND ${MESHBLEND_HARNESS}/mpi_compare.sh ${MESHBLEND_PROGRAM}
      ${_scene} ${_out}/mpi_${_field0} 2 ${_field2} ${_arguments})
  meshblend_test(NAME mpi.${_field0}.3_ranks LABEL mpi TIMEOUT 300
    PROCESSORS 2
    COMMAND ${MESHBLEND_HARNESS}/mpi_compare.sh ${MESHBLEND_PROGRAM}
      ${_scene} ${_out}/mpi_${_field0}_3_ranks 3 ${_field2} ${_arguments})
endforeach()

# Serial against parallel on a distributed mesh: distributed_cases.txt.
meshblend_read_cases(${CMAKE_CURRENT_SOURCE_DIR}/distributed_cases.txt _cases)
foreach(_line ${_cases})
  meshblend_case_fields("${_line}" 5 _field)
  meshblend_case_scene("${_field1}" _scene ${CMAKE_CURRENT_SOURCE_DIR})
  meshblend_case_arguments("${_field4}" _arguments ${CMAKE_CURRENT_SOURCE_DIR})
  meshblend_test(NAME mpi.distributed.${_field0} LABEL mpi TIMEOUT 300
    PROCESSORS 2
    COMMAND ${MESHBLEND_HARNESS}/mpi_compare.sh ${MESHBLEND_PROGRAM}
      ${_scene} ${_out}/mpi_distributed_${_field0} ${_field2} ${_field3}
      --mesh distributed --set "Mesh/Parallel mesh=distributed"
      ${_arguments})
  # ... and on the other of two and three ranks.
  if(_field2 EQUAL 2)
    set(_other 3)
  else()
    set(_other 2)
  endif()
  meshblend_test(NAME mpi.distributed.${_field0}.${_other}_ranks LABEL mpi
    TIMEOUT 300 PROCESSORS 2
    COMMAND ${MESHBLEND_HARNESS}/mpi_compare.sh ${MESHBLEND_PROGRAM}
      ${_scene} ${_out}/mpi_distributed_${_field0}_${_other}_ranks ${_other}
      ${_field3} --mesh distributed --set "Mesh/Parallel mesh=distributed"
      ${_arguments})
endforeach()

# The distributed particles on three ranks: every particle once, the ghost
# particles cover every own cell (the unit test, run by one rank as unit.*).
meshblend_test(NAME mpi.distributed.particles LABEL mpi TIMEOUT 120
  PROCESSORS 2
  COMMAND mpirun --allow-run-as-root --oversubscribe -np 3
    $<TARGET_FILE:meshblend_unit_tests>
    --gtest_filter=DistributedParticles*)

# The hybrid on three ranks: each own cell's zone and functions as in the
# serial space, every DoF owned once (the unit test, run by one rank too).
meshblend_test(NAME mpi.distributed.hybrid_space LABEL mpi TIMEOUT 120
  PROCESSORS 2
  COMMAND mpirun --allow-run-as-root --oversubscribe -np 3
    $<TARGET_FILE:meshblend_unit_tests>
    --gtest_filter=DistributedHybrid.*)

# The partition by cost on three ranks: p4est's weighted repartition
# balances the hybrid's cost where one by cell count does not (the unit
# test, run by one rank too).
meshblend_test(NAME mpi.distributed.partition_by_cost LABEL mpi TIMEOUT 120
  PROCESSORS 2
  COMMAND mpirun --allow-run-as-root --oversubscribe -np 3
    $<TARGET_FILE:meshblend_unit_tests>
    --gtest_filter=PartitionByCost.*)

# The solution on three ranks: each holds the coefficients of its own
# cells only, and its errors are the serial ones (the unit test, run by
# one rank too).
meshblend_test(NAME mpi.distributed.solution_per_rank LABEL mpi TIMEOUT 120
  PROCESSORS 2
  COMMAND mpirun --allow-run-as-root --oversubscribe -np 3
    $<TARGET_FILE:meshblend_unit_tests>
    --gtest_filter=DistributedSolution.*)

# A particle file on the distributed mesh (3 ranks): a particle that no
# rank holds, or one that repeats another (found by the rank that holds
# both), is named on every rank, the first in the file as on one process.
function(meshblend_distributed_particle_refusal name file message)
  meshblend_test(NAME mpi.distributed.${name} LABEL mpi
    TIMEOUT 120 PROCESSORS 2
    COMMAND ${MESHBLEND_HARNESS}/expect_failure.sh "${file}:${message}"
      mpirun --allow-run-as-root --oversubscribe -np 3 ${MESHBLEND_PROGRAM}
      ${_scenes}/stability/irregular_particles.prm --quiet
      --set "Mesh/Parallel mesh=distributed"
      --set "Particles/File=${MESHBLEND_TEST_DATA}/${file}"
      --output ${_out}/mpi_${name})
endfunction()
meshblend_distributed_particle_refusal(particle_outside_is_refused
  outside_particles.txt "3: the particle lies outside the domain")
meshblend_distributed_particle_refusal(particle_duplicate_is_refused
  particles_duplicate.txt "4: the particle repeats the one of line 2")
meshblend_distributed_particle_refusal(particle_first_fault_is_named
  particles_outside_then_repeated.txt
  "3: the particle lies outside the domain")

# A failure that one rank finds in its own cells stops every rank, with the
# message, instead of leaving the others waiting.
meshblend_test(NAME mpi.singular_moment_matrix_stops_all_ranks LABEL mpi
  TIMEOUT 120 PROCESSORS 2
  COMMAND ${MESHBLEND_HARNESS}/expect_failure.sh "moment matrix cannot be inverted"
    ${_mpirun} ${MESHBLEND_PROGRAM} ${_scenes}/stability/irregular_particles.prm
    --quiet --set Method/Dilation=1.2 --set Method/Degree=2
    --output ${_out}/mpi_singular_moment_matrix)

# Output that runs a program after writing (the gnuplot picture) is done by
# rank 0 alone: two ranks must finish and leave the picture.
meshblend_test(NAME mpi.error_vs_runtime_plot LABEL mpi TIMEOUT 120 PROCESSORS 2
  COMMAND ${MESHBLEND_HARNESS}/expect_outputs.sh ${_out}/mpi_error_vs_runtime
    "summary.json error_vs_runtime.csv error_vs_runtime.png"
    ${_mpirun} ${MESHBLEND_PROGRAM}
    ${_scenes}/error_vs_runtime.prm --quiet --set Mesh/Refinements=2
    --set "Output/Timing repeats=1" --set "Method/Compare=fem, hybrid"
    --output ${_out}/mpi_error_vs_runtime)

# The DoF distribution: owned DoFs add up, the meshfree ranks hold ghosts,
# and the meshfree ghost layer is wider than FEM's.
meshblend_test(NAME mpi.ghost_layer LABEL mpi TIMEOUT 120 PROCESSORS 2
  COMMAND ${MESHBLEND_HARNESS}/mpi_ghost_layer.sh ${MESHBLEND_PROGRAM}
    ${_scenes}/hybrid_q1_square.prm ${_out}/mpi_ghost_layer 2)

# Parallel VTU: every rank writes the cells it owns, rank 0 the PVTU record
# that lists the pieces, and the PVD names the records.
set(_pieces)
foreach(_level 0 1)
  list(APPEND _pieces hybrid-q1-mls-1_level${_level}.pvtu
    hybrid-q1-mls-1_level${_level}.0000.vtu
    hybrid-q1-mls-1_level${_level}.0001.vtu)
endforeach()
string(REPLACE ";" " " _pieces "${_pieces}")
meshblend_test(NAME mpi.parallel_vtu_pieces LABEL mpi TIMEOUT 120 PROCESSORS 2
  COMMAND ${MESHBLEND_HARNESS}/expect_outputs.sh ${_out}/mpi_pvtu
    "summary.json hybrid-q1-mls-1.pvd ${_pieces}"
    ${_mpirun} ${MESHBLEND_PROGRAM}
    ${_scenes}/hybrid_q1_square.prm --quiet --set Mesh/Refinements=2
    --set "Method/Compare=hybrid:1" --set "Expectations/L2 rate=-1"
    --set "Expectations/H1 rate=-1" --output ${_out}/mpi_pvtu)
