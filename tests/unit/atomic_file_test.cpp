// Files written as one: all or none of them replaced, and no temporary file left.
#include <catch2/catch.hpp>

#include <fstream>

#include "io/atomic_file.h"
#include "support.h"

namespace stalk::test {
namespace {

namespace fs = std::filesystem;

TEST_CASE("files written together replace their targets all or not at all", "[io]") {
  const fs::path dir = fresh_folder("atomic_all");
  std::ofstream(dir / "a.txt") << "old a";
  std::ofstream(dir / "b.txt") << "old b";
  io::write_atomic_all({{dir / "a.txt", "new a"}, {dir / "b.txt", "new b"}});
  CHECK(file_text(dir / "a.txt") == "new a");
  CHECK(file_text(dir / "b.txt") == "new b");

  // The second cannot be written (its folder does not exist): the first keeps its old content.
  CHECK_THROWS_WITH(
      io::write_atomic_all({{dir / "a.txt", "newer a"}, {dir / "none" / "b.txt", "x"}}),
      Catch::Contains("cannot write") && Catch::Contains("b.txt"));
  CHECK(file_text(dir / "a.txt") == "new a");
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    INFO(e.path().string());
    CHECK((e.path().filename() == "a.txt" || e.path().filename() == "b.txt"));
    ++n;
  }
  CHECK(n == 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stalk::test
