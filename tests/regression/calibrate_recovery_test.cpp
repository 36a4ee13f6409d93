// `stalk calibrate` end to end on tests/calibrate/tension_recovery.yaml, whose targets are a
// run of the model itself with the normal stiffness at 1.2e10 N/m^3: the pipeline must find the
// normal stiffness significant and the steel restitution (which cannot act between grips) not,
// recover 1.2e10 N/m^3, meet every target at the confirmation run, write its report, and write
// a calibrated load case that `stalk tension` runs to the confirmation's result.
#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support.h"

namespace stalk::test {
namespace {

TEST_CASE("a calibration recovers the stiffness its targets were made with", "[calibrate][slow]") {
  const auto out = fresh_folder("calibrate_recovery");
  const std::string cal = (kSourceDir / "tests" / "calibrate" / "tension_recovery.yaml").string();
  const std::string cmd = std::string(STALK_BINARY) + " calibrate " + cal + " --out " +
                          (out / "cal").string() + " --quiet > " + (out / "log.txt").string() +
                          " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const nlohmann::json j = read_json(out / "cal" / "calibration.json");

  // Screening: Sn and St carried (significant), the steel restitution fixed.
  const auto& factors = j["factors"];
  REQUIRE(factors.size() == 3);
  CHECK(factors[0]["carried"] == true);
  CHECK(factors[2]["carried"] == false);
  CHECK(factors[2]["calibrated"].get<double>() == 0.3);
  for (const auto& effects : j["screening"]["effects"])
    for (const auto& e : effects["effects"])
      if (e["factor"] == "e_steel") CHECK(e["significant"] == false);
  // Recovered within 2 %; every target met within 3 % at the confirmation.
  const double sn = factors[0]["calibrated"].get<double>();
  INFO("recovered Sn = " << sn);
  CHECK(close_rel(sn, 1.2e10, 0.02));
  for (const auto& r : j["responses"]) {
    INFO(r["label"].get<std::string>() << ": " << r["confirmed_relative_error"].get<double>());
    CHECK(std::abs(r["confirmed_relative_error"].get<double>()) < 0.03);
  }
  // The ascent improved on the screening's centre, and the report has its stages and figures.
  const auto& steps = j["ascent"]["points"];
  CHECK(steps[j["ascent"]["best_step"].get<std::size_t>()]["objective"].get<double>() <=
        steps[0]["objective"].get<double>());
  std::ifstream report(out / "cal" / "report.md");
  const std::string md((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  for (const char* section :
       {"## Result", "## 1. Screening", "## 2. Steepest ascent", "## 3. Central composite design",
        "## 4. Optimum and confirmation", "figures/pareto_tension_initial_stiffness.svg"})
    CHECK(md.find(section) != std::string::npos);

  // The calibrated load case runs to the confirmation's result (any thread count, bit for bit).
  const std::string run = std::string(STALK_BINARY) + " tension " +
                          (out / "cal" / "calibrated" / "tension.yaml").string() +
                          " --no-frames --quiet --out " + (out / "again").string() + " >> " +
                          (out / "log.txt").string() + " 2>&1";
  REQUIRE(std::system(run.c_str()) == 0);
  const nlohmann::json again = read_json(out / "again" / "summary.json");
  const nlohmann::json confirm =
      read_json(out / "cal" / "4-confirm" / "runs" / "0000" / "summary.json");
  CHECK(again["derived"]["initial_stiffness"]["slope"] ==
        confirm["derived"]["initial_stiffness"]["slope"]);
  CHECK(again["derived"]["peak_force"] == confirm["derived"]["peak_force"]);
}

}  // namespace
}  // namespace stalk::test
