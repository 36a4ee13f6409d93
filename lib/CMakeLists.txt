# The library: one folder per concept, namespace stalk::<folder>.
file(GLOB embedded_inputs CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/materials/*.yaml" "${PROJECT_SOURCE_DIR}/specimens/*.yaml"
     "${PROJECT_SOURCE_DIR}/loadcases/*.yaml")
set(embedded_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp")
stalk_embed("${embedded_cpp}" "${PROJECT_SOURCE_DIR}" ${embedded_inputs})

file(GLOB_RECURSE lib_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
# The one file that includes CGAL is built on its own, so that CGAL's compile options
# (-frounding-math) stay off the rest of the library; linking the object library adds its
# objects and, as link-only dependencies, CGAL's libraries (gmp, mpfr).
set(cgal_sources "${CMAKE_CURRENT_SOURCE_DIR}/tool/mesh_shape.cpp")
list(REMOVE_ITEM lib_sources ${cgal_sources})
add_library(stalk_cgal OBJECT ${cgal_sources})
target_include_directories(stalk_cgal PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(stalk_cgal PRIVATE Eigen3::Eigen CGAL::CGAL stalk_warnings)

add_library(stalk_lib ${lib_sources}
  "${embedded_cpp}")
target_include_directories(stalk_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(stalk_lib
  PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
         Boost::headers
  PRIVATE stalk_warnings ${VTK_LIBRARIES} stalk_cgal NLopt::nlopt)
target_compile_definitions(stalk_lib PRIVATE STALK_VERSION="${PROJECT_VERSION}")
if(MPI_CXX_FOUND)
  target_link_libraries(stalk_lib PUBLIC MPI::MPI_CXX)
  target_compile_definitions(stalk_lib PUBLIC STALK_HAVE_MPI=1)
endif()
vtk_module_autoinit(TARGETS stalk_lib MODULES ${VTK_LIBRARIES})
# No multiply–add is fused anywhere (the option is public, so the tests' reference code is built
# the same way): the lanes' SIMD clones, their baseline clones and the scalar kernels they must
# reproduce then round alike on any processor, x86-64 or not.
target_compile_options(stalk_lib PUBLIC -ffp-contract=off)
# The lanes' sqrt must vectorize (errno is never read by the library), and the contact lanes'
# selects become blends only where a comparison may not trap (no floating-point trap is ever
# enabled). Neither option changes a rounded result.
set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/bond/parallel_bond_lanes.cpp"
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/contact/hertz_mindlin_lanes.cpp"
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
add_library(stalk::lib ALIAS stalk_lib)

# The lane kernels once more per clone, each built alone as that clone is (base/lanes.h,
# STALK_LANE_ALONE), with the source options above: tests/lanes links each in place of the
# library's clones, so that every clone is tested against the scalar kernels wherever the
# processor can run it, not only the one the loader picks.
if(STALK_BUILD_TESTS AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  foreach(clone IN ITEMS x86-64-v4 x86-64-v3 default)
    add_library(stalk_lanes_${clone} OBJECT
                "${CMAKE_CURRENT_SOURCE_DIR}/bond/parallel_bond_lanes.cpp"
                "${CMAKE_CURRENT_SOURCE_DIR}/contact/hertz_mindlin_lanes.cpp")
    target_compile_definitions(stalk_lanes_${clone} PRIVATE STALK_LANE_ALONE)
    if(NOT clone STREQUAL "default")
      target_compile_definitions(stalk_lanes_${clone} PRIVATE STALK_LANE_ARCH="${clone}")
    endif()
    # The library's public options (-ffp-contract=off, OpenMP's simd, Eigen, the includes).
    target_link_libraries(stalk_lanes_${clone} PRIVATE stalk_lib stalk_warnings)
  endforeach()
endif()
