# Tests: unit/ (kernels and modules), verification/ (against closed forms), regression/
# (pinned results), config/ (bad input through the real command line), lanes/ (each clone of
# the lane kernels). All run by ctest.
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
catch_discover_tests(stalk_tests PROPERTIES FIXTURES_SETUP verification_results
                                             FIXTURES_REQUIRED verification_clean)

# docs/verification.md is the table of measured errors the verification tests record.
add_test(NAME verification.clean_results
         COMMAND ${CMAKE_COMMAND} -E rm -rf "${CMAKE_CURRENT_BINARY_DIR}/verification")
set_tests_properties(verification.clean_results PROPERTIES FIXTURES_SETUP verification_clean)
add_test(NAME docs.verification_table_is_measured
         COMMAND ${CMAKE_COMMAND} -DRESULTS=${CMAKE_CURRENT_BINARY_DIR}/verification
                 -DHEADER=${CMAKE_CURRENT_SOURCE_DIR}/verification_header.md
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/verification.md
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/verification.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/assemble_verification.cmake)
set_tests_properties(docs.verification_table_is_measured PROPERTIES
                     FIXTURES_REQUIRED "verification_results;verification_clean")

# Every clone of the lane kernels against the scalar kernels, not only the one the loader
# picks (tests/lanes/lanes_main.cpp).
foreach(clone IN ITEMS x86-64-v4 x86-64-v3 default)
  if(TARGET stalk_lanes_${clone})
    add_executable(stalk_lane_tests_${clone} lanes/lanes_main.cpp
                   unit/parallel_bond_lanes_test.cpp unit/hertz_mindlin_lanes_test.cpp
                   $<TARGET_OBJECTS:stalk_lanes_${clone}>)
    target_include_directories(stalk_lane_tests_${clone} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(stalk_lane_tests_${clone} PRIVATE stalk::lib Catch2::Catch2
                                                            stalk_warnings)
    target_compile_definitions(stalk_lane_tests_${clone} PRIVATE
      STALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STALK_LANE_CLONE="${clone}")
    add_test(NAME lanes.${clone}_clone_gives_the_scalar_bits COMMAND stalk_lane_tests_${clone})
    set_tests_properties(lanes.${clone}_clone_gives_the_scalar_bits PROPERTIES
                         SKIP_RETURN_CODE 77)
  endif()
endforeach()

# No heap allocation inside the step loop.
add_executable(stalk_alloc_test alloc/no_allocation_test.cpp)
target_include_directories(stalk_alloc_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(stalk_alloc_test PRIVATE stalk::lib stalk_warnings)
target_compile_definitions(stalk_alloc_test PRIVATE STALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME engine.no_allocation_in_step_loop COMMAND stalk_alloc_test)

add_subdirectory(config)

# Every Catch test reaches ctest under its whole name.
add_test(NAME tests.names_are_whole_in_ctest
         COMMAND ${CMAKE_COMMAND} -DTESTS=${CMAKE_CURRENT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)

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

# Ctrl-C during a load test leaves complete files.
add_test(NAME load.interrupt_leaves_complete_files
         COMMAND "${STALK_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/regression/interrupt_test.sh"
                 $<TARGET_FILE:stalk> "${CMAKE_CURRENT_BINARY_DIR}/interrupt")
set_tests_properties(load.interrupt_leaves_complete_files PROPERTIES TIMEOUT 300)

# With MPI built: mpirun -np 2 gives the study table the local runner gives.
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME study.mpirun_equals_local
           COMMAND "${STALK_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/regression/mpi_study_test.sh"
                   $<TARGET_FILE:stalk> "${MPIEXEC_EXECUTABLE}" "${CMAKE_CURRENT_BINARY_DIR}/mpi-study")
  set_tests_properties(study.mpirun_equals_local PROPERTIES TIMEOUT 600)
endif()

# The shipped diagnoses (the tutorial's and the real-data check) read and check: dataset,
# model, effects (nothing runs).
foreach(diagnosis tomato_example tomato_literature tomato_blind)
  add_test(NAME docs.diagnosis_${diagnosis}_checks
           COMMAND $<TARGET_FILE:stalk> diagnose
                   "${PROJECT_SOURCE_DIR}/specimens/diagnoses/${diagnosis}.yaml" --check)
endforeach()
# The shipped blind tests read and check (nothing runs).
foreach(blind tomato_blind tomato_blind_ci tomato_blind_nulls tomato_blind_fibres)
  add_test(NAME docs.blind_${blind}_checks
           COMMAND $<TARGET_FILE:stalk> blind-test
                   "${PROJECT_SOURCE_DIR}/specimens/blind/${blind}.yaml" --check)
endforeach()
# The full blind test in four load cases: tomato_blind.yaml with the four-case diagnosis.
add_test(NAME docs.blind_tomato_blind_four_checks
         COMMAND $<TARGET_FILE:stalk> blind-test
                 "${PROJECT_SOURCE_DIR}/specimens/blind/tomato_blind.yaml"
                 --set diagnosis=../diagnoses/tomato_blind_four.yaml --check)
