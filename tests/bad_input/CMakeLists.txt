# Bad input: a non-zero exit, a message naming the problem, and (where the
# run gets an output directory) the summary.json of an earlier run left
# untouched.
set(_scenes ${MESHBLEND_SCENES})
set(_out ${MESHBLEND_SCENE_OUT})
set(_keeps ${MESHBLEND_HARNESS}/expect_failure_keeps_summary.sh)
set(_expect_failure ${MESHBLEND_HARNESS}/expect_failure.sh)

# The cases of cases.txt; the timeout by group (the first part of the
# name): the diffusion cases keep the 120 s they had as
# diffusion_convergence runs.
set(_timeout_scene 60)
set(_timeout_wave 60)
set(_timeout_diffusion 120)
meshblend_read_cases(${CMAKE_CURRENT_SOURCE_DIR}/cases.txt _cases)
foreach(_line ${_cases})
  meshblend_case_fields("${_line}" 3 _field)
  string(REGEX MATCH "^[^.]+" _group "${_field0}")
  if(NOT DEFINED _timeout_${_group})
    message(FATAL_ERROR "bad_input/cases.txt: '${_field0}' is in no group "
      "(scene, wave, diffusion)")
  endif()
  string(REPLACE "." "_" _directory "bad_${_field0}")
  meshblend_case_arguments("${_field2}" _arguments ${CMAKE_CURRENT_SOURCE_DIR})
  meshblend_test(NAME bad-input.${_field0} LABEL bad-input
    TIMEOUT ${_timeout_${_group}}
    COMMAND ${_keeps} ${_out}/${_directory} "${_field1}"
      ${MESHBLEND_PROGRAM} ${_arguments} --quiet --output ${_out}/${_directory})
endforeach()

# Cases with an output directory of their own name (not bad_<group>_<name>).
# Elasticity: nu = 0.5 is refused with what to do instead.
meshblend_test(NAME bad-input.scene.incompressible_poisson_ratio
  LABEL bad-input TIMEOUT 60
  COMMAND ${_keeps} ${_out}/bad_nu
    "Poisson ratio 0.50* must lie in \\(-1, 0.5\\); 0.5 is incompressible"
    ${MESHBLEND_PROGRAM} ${_scenes}/timoshenko_beam.prm
      --set "Elasticity/Poisson ratio=0.5" --quiet --output ${_out}/bad_nu)
# A failure inside the threaded assembly (here a hybrid whose wide FE band
# leaves one particle in the core of the 4^3 cube) reaches the program's
# handler: the message with "meshblend: error:", exit 2, and the earlier
# summary.json kept, not an abort from a worker thread.
meshblend_test(NAME bad-input.scene.singular_moment_matrix_in_threaded_assembly
  LABEL bad-input TIMEOUT 60
  COMMAND ${_keeps} ${_out}/bad_threaded_assembly
    "meshblend: error: The meshfree moment matrix cannot be inverted"
    ${MESHBLEND_PROGRAM} ${_scenes}/cube_hybrid.prm
      --set "Mesh/Initial refinement=1" --set Mesh/Refinements=2
      --set Method/Compare=hybrid
      --quiet --output ${_out}/bad_threaded_assembly)

# An output directory that cannot be created: no summary.json to keep.
file(WRITE ${_out}/a_file "not a directory\n")
meshblend_test(NAME bad-input.scene.unwritable_output LABEL bad-input TIMEOUT 60
  COMMAND ${_expect_failure}
    "Cannot create the output directory '.*a_file/output': Not a directory"
    ${MESHBLEND_PROGRAM} --quiet --output ${_out}/a_file/output)
meshblend_test(NAME bad-input.diffusion.unwritable_output
  LABEL bad-input TIMEOUT 120
  COMMAND ${_expect_failure}
    "Cannot create the output directory '/proc/meshblend'"
    ${MESHBLEND_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/diffusion_square.prm
      --quiet --output /proc/meshblend)

# Mutated scenes (tests/harness/fuzz_scenes.py, a fixed seed): every run
# ends with a result or the program's own error message, never a signal,
# an uncaught exception or a hang, and a result is complete (summary.json
# parses, errors finite, CSV rows whole). Bases: the FEM square above, the
# meshfree square (hybrid, EFG-Nitsche, EFG-penalty, probes), the
# elasticity patch test, and two scenes whose gmsh mesh and particle file
# the harness also damages (fuzz_files.py).
meshblend_test(NAME bad-input.fuzz_scenes LABEL bad-input TIMEOUT 280
  COMMAND python3 ${MESHBLEND_HARNESS}/fuzz_scenes.py ${MESHBLEND_PROGRAM}
    ${_out}/fuzz_scenes 20261218 40
    ${CMAKE_CURRENT_SOURCE_DIR}/diffusion_square.prm
    ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_meshfree_square.prm
    ${_scenes}/elasticity_patch_fem.prm
    ${_scenes}/efg_particle_file_square.prm
    ${_scenes}/fem_q1_plate.prm)
