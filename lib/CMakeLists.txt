# The library: one folder per concept, namespace stalk::<folder>.
file(GLOB embedded_inputs CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/materials/*.yaml" "${PROJECT_SOURCE_DIR}/specimens/*.yaml")
set(embedded_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp")
stalk_embed("${embedded_cpp}" "${PROJECT_SOURCE_DIR}" ${embedded_inputs})

file(GLOB_RECURSE lib_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(stalk_lib ${lib_sources}
  "${embedded_cpp}")
target_include_directories(stalk_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(stalk_lib
  PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PRIVATE stalk_warnings ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS stalk_lib MODULES ${VTK_LIBRARIES})
add_library(stalk::lib ALIAS stalk_lib)
