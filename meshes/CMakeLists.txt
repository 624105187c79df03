# Every .geo source becomes a .msh in the build tree; generated meshes are never
# committed. MESHBLEND_MESH_DIR is where programs and tests find them.
set(MESHBLEND_MESH_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(_meshes)
set(_geo_names interval kirsch_quarter l_shape plate_with_hole square square_outline
  square_unstructured two_materials
  unit_cube)
foreach(_geo_name ${_geo_names})
  set(_geo ${CMAKE_CURRENT_SOURCE_DIR}/${_geo_name}.geo)
  get_filename_component(_name ${_geo} NAME_WE)
  # Each .geo names its dimension in a comment line "// dimension: N".
  file(STRINGS ${_geo} _dim_line REGEX "^// dimension: [123]")
  string(REGEX REPLACE "^// dimension: ([123]).*" "\\1" _dim "${_dim_line}")
  if(NOT _dim MATCHES "^[123]$")
    message(FATAL_ERROR "${_geo} lacks a '// dimension: N' line")
  endif()
  set(_msh ${CMAKE_CURRENT_BINARY_DIR}/${_name}.msh)
  add_custom_command(
    OUTPUT ${_msh}
    COMMAND ${GMSH_EXECUTABLE} -${_dim} -v 2 -format msh22 -o ${_msh} ${_geo}
    DEPENDS ${_geo}
    COMMENT "gmsh: ${_name}.geo -> ${_name}.msh")
  list(APPEND _meshes ${_msh})
endforeach()
add_custom_target(meshes ALL DEPENDS ${_meshes})
