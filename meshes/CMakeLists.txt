# Every .geo source becomes a .msh in the build tree; generated meshes are never
# committed. MESHBLEND_MESH_DIR is where programs and tests find them.
set(MESHBLEND_MESH_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(_meshes)
file(GLOB _geo_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.geo)
list(SORT _geo_files)
foreach(_geo ${_geo_files})
  get_filename_component(_name ${_geo} NAME_WE)
  set(_msh ${CMAKE_CURRENT_BINARY_DIR}/${_name}.msh)
  add_custom_command(
    OUTPUT ${_msh}
    COMMAND ${GMSH_EXECUTABLE} -v 2 -format msh22 -o ${_msh} ${_geo} -
    DEPENDS ${_geo}
    COMMENT "gmsh: ${_name}.geo -> ${_name}.msh")
  list(APPEND _meshes ${_msh})
endforeach()
add_custom_target(meshes ALL DEPENDS ${_meshes})
