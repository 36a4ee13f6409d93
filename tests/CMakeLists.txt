# Tests: unit/ (kernels and modules), verification/ (against closed forms), regression/
# (pinned results), config/ (bad input through the real command line). All run by ctest.
find_package(Catch2 REQUIRED)
include(Catch)

file(GLOB test_sources CONFIGURE_DEPENDS
     unit/*.cpp verification/*.cpp regression/*.cpp)
add_executable(stalk_tests catch_main.cpp ${test_sources})
target_include_directories(stalk_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(stalk_tests PRIVATE stalk::lib Catch2::Catch2 stalk_warnings ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS stalk_tests MODULES ${VTK_LIBRARIES})
target_compile_definitions(stalk_tests PRIVATE
  STALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STALK_BINARY="$<TARGET_FILE:stalk>"
  STALK_VERIFICATION_DIR="${CMAKE_CURRENT_BINARY_DIR}/verification")
add_dependencies(stalk_tests stalk)
catch_discover_tests(stalk_tests)

add_subdirectory(config)

# The format reference must equal what the schemas print.
add_test(NAME docs.specimen_format_is_generated
         COMMAND ${CMAKE_COMMAND} -DSTALK=$<TARGET_FILE:stalk>
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/specimen-format.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated_doc.cmake)

# The specimen examples of the user guide build.
add_test(NAME docs.user_guide_examples_build
         COMMAND ${CMAKE_COMMAND} -DSTALK=$<TARGET_FILE:stalk>
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/user-guide.md
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/doc-examples
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_examples.cmake)
