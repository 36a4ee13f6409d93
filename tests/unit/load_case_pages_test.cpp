// Each load-case page of the user guide (docs/load-cases/*.md) shows its built-in load case: a
// line "<!-- file: loadcases/NAME.yaml -->" followed by a ```yaml block that must equal that
// file, so the pages cannot drift from what `stalk shear|bend|tension|compress` runs.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "loadcase/registry.h"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_CASE("the load-case pages show the built-in load cases as they are", "[docs]") {
  const fs::path root = STALK_SOURCE_DIR;
  std::set<std::string> shown;
  const std::regex block("<!-- file: (\\S+) -->\n```yaml\n([^`]*)```");
  for (const auto& entry : fs::directory_iterator(root / "docs/load-cases")) {
    const std::string text = read(entry.path());
    int n = 0;
    for (std::sregex_iterator m(text.begin(), text.end(), block), end; m != end; ++m, ++n) {
      const std::string file = (*m)[1];
      INFO(entry.path().filename().string() << " shows " << file);
      REQUIRE(fs::exists(root / file));
      CHECK((*m)[2].str() == read(root / file));
      shown.insert(file);
    }
    INFO(entry.path().filename().string());
    CHECK(n > 0);
  }
  // Every registered test's default load case has its page.
  for (const auto& t : stalk::loadcase::registry())
    CHECK(shown.count(t.default_file) == 1);
}

}  // namespace
