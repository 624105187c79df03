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
