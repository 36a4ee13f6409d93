// The lane tests (unit/*_lanes_test.cpp) linked to lane kernels built for one instruction-set
// level alone (STALK_LANE_ARCH; lib/CMakeLists.txt), so that each clone the library carries is
// checked against the scalar kernels, whichever one the loader would pick here. A processor
// that cannot run the level skips it (exit code 77, ctest's SKIP_RETURN_CODE).
#define CATCH_CONFIG_RUNNER
#include <cstdio>

#include <catch2/catch.hpp>

int main(int argc, char* argv[]) {
  if (!__builtin_cpu_supports(STALK_LANE_ARCH)) {
    std::printf("this processor cannot run %s code: skipped\n", STALK_LANE_ARCH);
    return 77;
  }
  std::printf("lane kernels built for %s alone\n", STALK_LANE_ARCH);
  return Catch::Session().run(argc, argv);
}
