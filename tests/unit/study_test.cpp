// Studies: the runs a study file expands into (points × load cases × replicates, overrides in
// the units of the file), and a small study run end to end: two workers give the table one
// worker gives, a study run again reuses its finished runs, and a run that fails is recorded
// with its error while the others finish.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/document.h"
#include "study/study.h"
#include "support.h"

namespace stalk::test {
namespace {

namespace fs = std::filesystem;

study::Study study_from(const std::string& yaml) {
  return study::read_study(
      config::Document::load_text(yaml, "study.yaml", fs::temp_directory_path()));
}

TEST_CASE("a study expands into points × load cases × replicates", "[study]") {
  const study::Study s = study_from(R"(
name: s
load_cases: [shear, bend]
set: ["stop.displacement=1 mm"]
factors:
  - {key: specimen.bonds.normal_stiffness, low: 8e9 N/m^3, high: 1.2e10 N/m^3}
  - {key: speed, low: 50 mm/s, high: 100 mm/s}
design: {type: full_factorial}
replicates: {key: specimen.bonds.scatter.seed, values: [1, 2]}
)");
  REQUIRE(s.runs.size() == 4 * 2 * 2);
  const study::Run& r = s.runs[5];  // point 1, load case 0 (shear), replicate 1
  CHECK(r.point == 1);
  CHECK(r.load_case == "shear");
  CHECK(r.replicate == "2");
  CHECK(r.coded == std::vector<double>{1.0, -1.0});
  CHECK(r.overrides == std::vector<std::string>{"stop.displacement=1 mm",
                                                "specimen.bonds.normal_stiffness=12000000000 N/m^3",
                                                "speed=50 mm/s", "specimen.bonds.scatter.seed=2"});
  const study::Study pb = study_from(R"(
name: pb
load_cases: [shear]
factors:
  - {key: a, low: 0, high: 1}
  - {key: b, low: 0, high: 1}
  - {key: c, low: 0, high: 1}
design: {type: plackett_burman}
)");
  CHECK(pb.runs.size() == 12);
  CHECK(pb.runs[0].actual == std::vector<double>{1.0, 0.0, 1.0});  // + − +: the generator's row
  const study::Study list = study_from(R"(
name: l
load_cases: [shear]
factors: [{key: speed, low: 50 mm/s, high: 150 mm/s}]
design: {type: list, points: [{values: [75 mm/s]}]}
)");
  CHECK(list.runs[0].coded == std::vector<double>{-0.5});
  CHECK(list.runs[0].overrides.back() == "speed=75 mm/s");
}

std::string table_without_wall(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    // Drop the last two columns (wall_seconds, error), which a rerun changes.
    const auto last = line.rfind(',');
    const auto before = line.rfind(',', last - 1);
    out += line.substr(0, before) + "\n";
  }
  return out;
}

TEST_CASE("a study runs in parallel, resumes, and records a failed run", "[study]") {
  const study::Study s = study_from(R"(
name: small
load_cases: [shear]
set: ["stop.displacement=1 mm"]
factors: [{key: speed, low: 150 mm/s, high: 200 mm/s}]
design: {type: full_factorial}
)");
  const material::Library library(std::vector<fs::path>{});
  study::check_runs(s, library);
  const fs::path base = fresh_folder("study");
  study::Study one = s, two = s;
  one.workers = 1, two.workers = 2;
  const auto a = study::run_study(one, library, base / "one", {});
  const auto b = study::run_study(two, library, base / "two", {});
  for (const auto& r : a)
    CHECK(r.status == "finished");
  CHECK(table_without_wall(base / "one/results.csv") ==
        table_without_wall(base / "two/results.csv"));
  CHECK(a[1].summary["derived"]["peak_force"] == b[1].summary["derived"]["peak_force"]);

  const auto again = study::run_study(two, library, base / "two", {});
  for (const auto& r : again)
    CHECK(r.reused);
  CHECK(table_without_wall(base / "two/results.csv") ==
        table_without_wall(base / "one/results.csv"));

  // Run 1's folder is taken by a file: that run fails, the other finishes, the table says so.
  fs::create_directories(base / "three/runs");
  std::ofstream(base / "three/runs/0001") << "in the way\n";
  const auto c = study::run_study(two, library, base / "three", {});
  CHECK(c[0].status == "finished");
  CHECK(c[1].status == "failed");
  CHECK_FALSE(c[1].error.empty());
  std::ifstream csv(base / "three/results.csv");
  std::stringstream text;
  text << csv.rdbuf();
  CHECK(text.str().find(",failed,") != std::string::npos);
}

}  // namespace
}  // namespace stalk::test
