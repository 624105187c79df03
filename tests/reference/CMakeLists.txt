# verification.reference.<name>: a scene's summary.json and convergence.csv,
# without times and memory, equal the stored reference (cases.txt).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt _lines REGEX "^[^#].*\\|")
foreach(_line ${_lines})
  string(REPLACE "|" ";" _fields "${_line}")
  list(GET _fields 0 _name)
  list(GET _fields 1 _scene)
  list(LENGTH _fields _n)
  string(STRIP "${_name}" _name)
  string(STRIP "${_scene}" _scene)
  set(_overrides)
  if(_n GREATER 2)
    list(SUBLIST _fields 2 -1 _sets)
    foreach(_set ${_sets})
      string(STRIP "${_set}" _set)
      if(_set)
        list(APPEND _overrides --set "${_set}")
      endif()
    endforeach()
  endif()
  if(NOT _scene STREQUAL "default")
    set(_scene ${PROJECT_SOURCE_DIR}/examples/scenes/${_scene})
  endif()
  add_test(NAME verification.reference.${_name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_reference.py
      $<TARGET_FILE:meshblend_program> ${CMAKE_CURRENT_SOURCE_DIR}/${_name}
      ${CMAKE_CURRENT_BINARY_DIR}/${_name} "${_scene}" ${_overrides})
  set_tests_properties(verification.reference.${_name}
    PROPERTIES LABELS verification TIMEOUT 300)
endforeach()

# The same numbers, to the last printed digit, whatever VCI's pass keeps for
# the assembly (nothing, or a part of the cells: 1 MiB holds some of the
# finest level's), and on one assembly thread: the sums are added in cell
# order.
foreach(_variant
    "hybrid_vci_square|nothing_kept|Solver/Kept shape data MiB=0"
    "hybrid_vci_square|one_thread|Solver/Assembly threads=1"
    "elasticity_patch_vci|part_kept|Solver/Kept shape data MiB=1")
  string(REPLACE "|" ";" _fields "${_variant}")
  list(GET _fields 0 _name)
  list(GET _fields 1 _suffix)
  list(GET _fields 2 _set)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt _case REGEX "^${_name} *\\|")
  string(REPLACE "|" ";" _case "${_case}")
  list(GET _case 1 _scene)
  string(STRIP "${_scene}" _scene)
  add_test(NAME verification.reference.${_name}_${_suffix}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_reference.py
      $<TARGET_FILE:meshblend_program> ${CMAKE_CURRENT_SOURCE_DIR}/${_name}
      ${CMAKE_CURRENT_BINARY_DIR}/${_name}_${_suffix}
      ${PROJECT_SOURCE_DIR}/examples/scenes/${_scene} --set "${_set}")
  set_tests_properties(verification.reference.${_name}_${_suffix}
    PROPERTIES LABELS verification TIMEOUT 300)
endforeach()
