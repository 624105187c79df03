# Every ctest carries one label: unit, verification, bad-input, mpi or
# benchmark-smoke (ctest -L <label> runs one group). tests/README.md says
# where each kind lives and how to add one.
include(GoogleTest)

# Unit tests: the GoogleTest program (sources in unit/), built here so that
# it stays build/tests/meshblend_unit_tests.
add_executable(meshblend_unit_tests
  unit/main.cc
  unit/test_hybrid_space.cc
  unit/test_augmented_lagrangian.cc
  unit/test_projected_nitsche.cc
  unit/test_elasticity_fesystem.cc
  unit/test_kernel.cc
  unit/test_methods.cc
  unit/test_method_comparison.cc
  unit/test_memory.cc
  unit/test_neighbour_search.cc
  unit/test_shape_function_evaluator.cc
  unit/test_batched_products.cc
  unit/test_kept_shape_data.cc
  unit/test_checkerboard.cc
  unit/test_sph_estimate.cc
  unit/test_cell_integration.cc
  unit/test_dilatation_projection.cc
  unit/test_incompatible_modes.cc
  unit/test_vci.cc
  unit/test_error_quadrature.cc
  unit/test_wave.cc
  unit/test_scene_parameters.cc
  unit/test_distributed_particles.cc
  unit/test_distributed_hybrid.cc
  unit/test_partition_by_cost.cc
  unit/test_sparsity.cc
  unit/test_cells_holding.cc
  unit/test_distributed_solution.cc
  unit/test_direct_refinement.cc
  unit/test_local_to_global.cc
  )
target_link_libraries(meshblend_unit_tests meshblend GTest::gtest)
# Its reference sums must not be contracted into FMAs either.
set_source_files_properties(unit/test_batched_products.cc PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off")
set_source_files_properties(unit/test_scene_parameters.cc PROPERTIES
  COMPILE_DEFINITIONS "MESHBLEND_SCENE_DIR=\"${PROJECT_SOURCE_DIR}/examples/scenes\"")
deal_ii_setup_target(meshblend_unit_tests)
gtest_discover_tests(meshblend_unit_tests
  PROPERTIES LABELS unit TIMEOUT 300
  DISCOVERY_TIMEOUT 60)

# What the test folders below share. The tests run in build/examples and
# write below it, where they did when examples/CMakeLists.txt registered
# them (the README names paths there).
set(MESHBLEND_TEST_DIR ${PROJECT_BINARY_DIR}/examples)
set(MESHBLEND_SCENE_OUT ${MESHBLEND_TEST_DIR}/scenes)
set(MESHBLEND_SCENES ${PROJECT_SOURCE_DIR}/examples/scenes)
set(MESHBLEND_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(MESHBLEND_HARNESS ${CMAKE_CURRENT_SOURCE_DIR}/harness)
set(MESHBLEND_PROGRAM $<TARGET_FILE:meshblend_program>)
set(MESHBLEND_LABELS unit verification bad-input mpi benchmark-smoke)

# meshblend_test(NAME <name> LABEL <label> TIMEOUT <seconds>
#                [PROCESSORS <n>] [WORKING_DIRECTORY <dir>]
#                COMMAND <program> <arguments>...)
# One ctest with one of MESHBLEND_LABELS; it runs in MESHBLEND_TEST_DIR
# unless WORKING_DIRECTORY says otherwise.
function(meshblend_test)
  cmake_parse_arguments(PARSE_ARGV 0 _test ""
    "NAME;LABEL;TIMEOUT;PROCESSORS;WORKING_DIRECTORY" "COMMAND")
  if(NOT _test_LABEL IN_LIST MESHBLEND_LABELS)
    message(FATAL_ERROR "test ${_test_NAME}: label '${_test_LABEL}' is not "
      "one of ${MESHBLEND_LABELS}")
  endif()
  if(NOT _test_WORKING_DIRECTORY)
    set(_test_WORKING_DIRECTORY ${MESHBLEND_TEST_DIR})
  endif()
  add_test(NAME ${_test_NAME} COMMAND ${_test_COMMAND}
    WORKING_DIRECTORY ${_test_WORKING_DIRECTORY})
  set_tests_properties(${_test_NAME} PROPERTIES
    LABELS ${_test_LABEL} TIMEOUT ${_test_TIMEOUT})
  if(_test_PROCESSORS)
    set_tests_properties(${_test_NAME} PROPERTIES
      PROCESSORS ${_test_PROCESSORS})
  endif()
endfunction()

# meshblend_read_cases(<file> <variable>): the case lines of a cases.txt
# (blank lines and lines starting with # dropped) into <variable>; editing
# the file re-runs cmake.
function(meshblend_read_cases _file _variable)
  file(STRINGS ${_file} _lines)
  list(FILTER _lines EXCLUDE REGEX "^[ \t]*(#.*)?$")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_file})
  set(${_variable} "${_lines}" PARENT_SCOPE)
endfunction()

# meshblend_case_fields(<line> <n> <prefix>): splits a case line at " | "
# into <prefix>0 ... <prefix><n-1>, trimmed; missing trailing fields are
# empty, more than <n> fields is an error.
function(meshblend_case_fields _line _n _prefix)
  string(REPLACE " | " ";" _fields "${_line}")
  list(LENGTH _fields _count)
  if(_count GREATER _n)
    message(FATAL_ERROR "case '${_line}': ${_count} fields, at most ${_n}")
  endif()
  math(EXPR _last "${_n} - 1")
  foreach(_i RANGE ${_last})
    set(_field "")
    if(_i LESS _count)
      list(GET _fields ${_i} _field)
      string(STRIP "${_field}" _field)
    endif()
    set(${_prefix}${_i} "${_field}" PARENT_SCOPE)
  endforeach()
endfunction()

# meshblend_case_arguments(<text> <variable> <directory>): the arguments
# field of a case line, split like a shell line ("..." keeps spaces), with
# @scenes@ (examples/scenes), @data@ (tests/data) and @here@ (<directory>,
# the folder of the cases file) replaced in every argument.
function(meshblend_case_arguments _text _variable _directory)
  separate_arguments(_arguments UNIX_COMMAND "${_text}")
  set(_result)
  foreach(_argument IN LISTS _arguments)
    string(REPLACE "@scenes@" "${MESHBLEND_SCENES}" _argument "${_argument}")
    string(REPLACE "@data@" "${MESHBLEND_TEST_DATA}" _argument "${_argument}")
    string(REPLACE "@here@" "${_directory}" _argument "${_argument}")
    list(APPEND _result "${_argument}")
  endforeach()
  set(${_variable} "${_result}" PARENT_SCOPE)
endfunction()

# meshblend_case_scene(<text> <variable> <directory>): the scene field of a
# case line: relative to examples/scenes, or a path with @here@ (a test-only
# scene next to the cases file) and the other replacements above.
function(meshblend_case_scene _text _variable _directory)
  meshblend_case_arguments("${_text}" _scene ${_directory})
  if(NOT IS_ABSOLUTE "${_scene}")
    set(_scene ${MESHBLEND_SCENES}/${_scene})
  endif()
  set(${_variable} "${_scene}" PARENT_SCOPE)
endfunction()

# Checks of the source tree itself.
meshblend_test(NAME unit.format LABEL unit TIMEOUT 300
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMAND ${MESHBLEND_HARNESS}/check_format.sh ${PROJECT_SOURCE_DIR})
# The include layering of include/meshblend/ and source/: the table at the
# top of check_layering.sh (source/README.md explains the layers).
meshblend_test(NAME unit.layering LABEL unit TIMEOUT 60
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMAND ${MESHBLEND_HARNESS}/check_layering.sh ${PROJECT_SOURCE_DIR})
# No library file over 600 lines and no function over 100 (a longer one
# holds more than one concern).
meshblend_test(NAME unit.sizes LABEL unit TIMEOUT 60
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMAND python3 ${MESHBLEND_HARNESS}/check_sizes.py ${PROJECT_SOURCE_DIR})

add_subdirectory(verification)
add_subdirectory(bad_input)
add_subdirectory(mpi)
add_subdirectory(benchmark_smoke)
add_subdirectory(reference)
