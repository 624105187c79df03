# Verification: runs whose own checks decide (a scene's Expectations
# section, or an example program's --verify).
set(_scenes ${MESHBLEND_SCENES})
set(_out ${MESHBLEND_SCENE_OUT})

# The example programs' own checks (examples/*/).
foreach(_degree 1 2)
  meshblend_test(NAME verification.sph_vs_mls.degree${_degree}
    LABEL verification TIMEOUT 300
    COMMAND sph_vs_mls --verify --degree ${_degree}
      --output ${MESHBLEND_TEST_DIR}/sph_vs_mls_degree${_degree})
endforeach()
meshblend_test(NAME verification.collocation_1d LABEL verification TIMEOUT 300
  COMMAND collocation_1d --verify --output ${MESHBLEND_TEST_DIR}/collocation_1d_output)

# Every shipped scene (examples/scenes/*.prm, wave/*.prm) is a test of its
# own: verification.scene.<name> or verification.wave.<name>, decided by
# its Expectations section. Not these, which have tests of their own below
# or in the other folders:
#   plate_hybrid_fem_efg.prm  the built-in default scene: verification.scene.default
#                             runs `meshblend` without arguments (and checks the
#                             tables and VTU files it writes)
#   error_vs_runtime.prm      a benchmark (timing repeats, a gnuplot picture): run
#                             small by benchmark-smoke.error_vs_runtime and
#                             mpi.error_vs_runtime_plot
#   locking_square.prm        a study with nothing to expect of its rates:
#                             verification.scene.locking_square checks that every
#                             method runs and locking.csv is written
#   locking_square_bbar.prm   run one level coarser by the case
#                             scene.locking_square_bbar of cases.txt
#   wave/string_unstable_at_1.1_critical.prm
#                             must fail: verification.wave.unstable_at_1.1_critical_*
#                             and bad-input.wave.step_above_critical
set(_not_plain_scenes plate_hybrid_fem_efg.prm error_vs_runtime.prm
  locking_square.prm locking_square_bbar.prm)
set(_not_plain_waves string_unstable_at_1.1_critical.prm)
file(GLOB _plain RELATIVE ${_scenes} CONFIGURE_DEPENDS ${_scenes}/*.prm)
list(REMOVE_ITEM _plain ${_not_plain_scenes})
string(REPLACE ".prm" "" _plain "${_plain}")
foreach(_scene ${_plain})
  meshblend_test(NAME verification.scene.${_scene} LABEL verification TIMEOUT 300
    COMMAND meshblend_program ${_scenes}/${_scene}.prm --quiet
      --output ${_out}/${_scene})
endforeach()

# The variants of cases.txt: a scene with --set overrides.
meshblend_read_cases(${CMAKE_CURRENT_SOURCE_DIR}/cases.txt _cases)
foreach(_line ${_cases})
  meshblend_case_fields("${_line}" 4 _field)
  meshblend_case_scene("${_field1}" _scene ${CMAKE_CURRENT_SOURCE_DIR})
  meshblend_case_arguments("${_field3}" _arguments ${CMAKE_CURRENT_SOURCE_DIR})
  meshblend_test(NAME verification.${_field0} LABEL verification TIMEOUT 300
    COMMAND meshblend_program ${_scene} --quiet ${_arguments}
      --output ${_out}/${_field2})
endforeach()

# Probe points from a file: probes.csv is written and u_h matches u there.
meshblend_test(NAME verification.scene.probe_file LABEL verification TIMEOUT 300
  COMMAND ${MESHBLEND_HARNESS}/expect_outputs.sh ${_out}/probe_file
    "probes.csv summary.json"
    ${MESHBLEND_PROGRAM} ${_scenes}/square_neumann_reaction.prm --quiet
      --set "Method/Compare=hybrid" --set Mesh/Refinements=3
      --set "Expectations/Min L2 rate=-1" --set "Expectations/Min H1 rate=-1"
      --set "Output/Probe file=${MESHBLEND_TEST_DATA}/probe_points_2d.txt"
      --output ${_out}/probe_file)

# The quadratic patch test against the Gauss order: with VCI exact at every
# order, without VCI not at any; the errors go to patch_test_quadrature.csv.
meshblend_test(NAME verification.scene.patch_test_quadrature
  LABEL verification TIMEOUT 300
  COMMAND ${MESHBLEND_HARNESS}/patch_test_quadrature.sh ${MESHBLEND_PROGRAM}
    ${_scenes}/patch_test_quadratic_vci_lshape.prm
    ${_out}/patch_test_quadrature "2 4 8")

# The locking study: every method at four Poisson ratios; it must run
# (no solver failure, no non-finite error) and write locking.csv.
meshblend_test(NAME verification.scene.locking_square LABEL verification TIMEOUT 300
  COMMAND ${MESHBLEND_HARNESS}/expect_outputs.sh ${_out}/locking_square
    "locking.csv summary.json"
    ${MESHBLEND_PROGRAM} ${_scenes}/locking_square.prm --quiet
      --output ${_out}/locking_square)

# The README's main job: `meshblend` without arguments, in a directory of
# its own, must pass its expectations and write the tables and VTU files.
set(_default_dir ${_out}/default)
file(MAKE_DIRECTORY ${_default_dir})
meshblend_test(NAME verification.scene.default LABEL verification TIMEOUT 300
  WORKING_DIRECTORY ${_default_dir}
  COMMAND ${MESHBLEND_HARNESS}/expect_outputs.sh ${_default_dir}/output
    "summary.json convergence.csv fem-q1.pvd fem-q1_level3.vtu efg-mls-1-nitsche_level3.vtu hybrid-bridging-q2-mls-1_level3.vtu hybrid-bridging-q2-mls-1_particles.vtu"
    ${MESHBLEND_PROGRAM} --quiet)

# --print-parameters writes a scene that reads back as the same scene, and
# the built-in default scene is the shipped plate_hybrid_fem_efg.prm (every
# other shipped scene's round trip: the unit test
# SceneParameters.PrintedSceneReadsBackAsTheSameScene).
meshblend_test(NAME verification.scene.print_parameters_round_trip
  LABEL verification TIMEOUT 300
  COMMAND ${MESHBLEND_HARNESS}/print_parameters_roundtrip.sh
    ${MESHBLEND_PROGRAM} ${_out}/round_trip
    ${_scenes}/plate_hybrid_fem_efg.prm ${_scenes}/kirsch_plate.prm
    ${_scenes}/wave/membrane_square.prm)

# The stability suite: every case of examples/scenes/stability/cases.txt
# (which the stability_report program reads too) is a test of its own.
set(_stability_cases ${_scenes}/stability/cases.txt)
file(STRINGS ${_stability_cases} _case_lines REGEX "^[a-z]")
foreach(_line ${_case_lines})
  string(REGEX REPLACE " *\\|.*" "" _case "${_line}")
  meshblend_test(NAME verification.stability.${_case} LABEL verification TIMEOUT 300
    COMMAND stability_report --case ${_case}
      --output ${MESHBLEND_TEST_DIR}/stability)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_stability_cases})

# Integration schemes: the soft modes of direct nodal integration against
# Gauss points, and none under stress points or SCNI (integration/).
meshblend_test(NAME verification.integration.spectrum LABEL verification
  TIMEOUT 300
  COMMAND integration_spectrum --check
    --output ${MESHBLEND_TEST_DIR}/integration)

# Waves: the plain wave scenes (see the list above).
set(_wave_dir ${_scenes}/wave)
file(GLOB _plain_waves RELATIVE ${_wave_dir} CONFIGURE_DEPENDS ${_wave_dir}/*.prm)
list(REMOVE_ITEM _plain_waves ${_not_plain_waves})
string(REPLACE ".prm" "" _plain_waves "${_plain_waves}")
foreach(_scene ${_plain_waves})
  meshblend_test(NAME verification.wave.${_scene} LABEL verification TIMEOUT 300
    COMMAND meshblend_program ${_wave_dir}/${_scene}.prm --quiet
      --output ${_out}/wave_${_scene})
endforeach()

# At 1.1 x critical every discretization is caught and stopped, and keeps
# the energy history up to the stop: one test per method (its --set value,
# then the label in its file names).
foreach(_case "fem:1 fem-q1" "hybrid:1 hybrid-q1-mls-1"
    "hybrid:2 hybrid-q2-mls-2" "collocation:2 collocation-2")
  separate_arguments(_case UNIX_COMMAND "${_case}")
  list(GET _case 0 _method)
  list(GET _case 1 _label)
  string(REPLACE ":" "_" _name "${_method}")
  meshblend_test(NAME verification.wave.unstable_at_1.1_critical_${_name}
    LABEL verification TIMEOUT 300
    COMMAND ${MESHBLEND_HARNESS}/expect_failure_writes.sh
      "The run of ${_label} is unstable: at t = .* the total energy has grown to"
      ${_out}/wave_unstable_${_name}/energy_${_label}.csv
      ${MESHBLEND_PROGRAM} ${_wave_dir}/string_unstable_at_1.1_critical.prm --quiet
      --set "Method/Compare=${_method}"
      --output ${_out}/wave_unstable_${_name})
endforeach()
