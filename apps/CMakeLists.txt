add_executable(stalk main.cpp build.cpp explain.cpp inputs.cpp list.cpp load_tests.cpp run.cpp study.cpp calibrate.cpp diagnose.cpp blind_test.cpp)
target_include_directories(stalk PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(stalk PRIVATE stalk::lib CLI11::CLI11 stalk_warnings)
