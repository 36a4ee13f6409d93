// `stalk blind-test` end to end on the small blind test CI runs
// (specimens/blind/tomato_blind_ci.yaml: fixture compliance and a weak bast–core interface at
// 2 replicate SDs, taper outside the library, one null; truth particles of 1.1 mm against the
// diagnosis' 1.0 mm). The labels must be sealed before the diagnoses and hold, no dataset may
// name its truth, the base model's calibration to the null specimens must remove most of the
// particle-size gap, the null dataset must not be pinned on an effect, the compliance
// dataset must rank and name fixture_compliance, and no effect model may end above the
// recalibrated model (one of its two starts). The full blind test is a benchmark
// (docs/validation.md).
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/sha256.h"
#include "diagnose/effects.h"
#include "support.h"

namespace stalk::test {
namespace {

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_CASE("a small blind test: sealed labels, a calibrated base, the null and the compliance",
          "[blind][slow]") {
  const auto out = fresh_folder("blind_test");
  const std::string cmd =
      fmt::format("{} blind-test {} --out {} --quiet > {} 2>&1", STALK_BINARY,
                  (kSourceDir / "specimens/blind/tomato_blind_ci.yaml").string(),
                  (out / "run").string(), (out / "log.txt").string());
  const int rc = std::system(cmd.c_str());
  INFO(file_text(out / "log.txt"));
  REQUIRE(rc == 0);
  const auto run = out / "run";

  // The seal: labels.sha256 holds the hash of labels.json, the one the score reports.
  const std::string hash = base::sha256_hex(file_text(run / "labels.json"));
  CHECK(file_text(run / "labels.sha256") == hash + "  labels.json\n");
  const nlohmann::json score = read_json(run / "score.json");
  CHECK(score["labels_sha256"] == hash);
  // No dataset names its truth.
  for (const auto& entry : std::filesystem::recursive_directory_iterator(run / "datasets"))
    if (entry.path().extension() == ".yaml")
      for (const diagnose::EffectInfo& e : diagnose::effect_library()) {
        INFO(entry.path().string() << " names " << e.name);
        CHECK(file_text(entry.path()).find(e.name) == std::string::npos);
      }

  // The calibration to the null specimens removes most of the particle-size gap (583 → 35.6
  // when written: axial compression of the regular lattice no longer fails once rolling
  // friction holds the spheres, theory §12, so its curve ends at the stop and the compression
  // peak rows are set by where the test stops).
  const nlohmann::json& cal = score["calibration"];
  CHECK(cal["chi2"].get<double>() < 0.1 * cal["chi2_base"].get<double>());
  REQUIRE(cal["set"].size() == 2);
  CHECK(cal["set"][0].size() == 5);

  REQUIRE(score["datasets"].size() == 4);
  int nulls = 0, compliance = 0;
  for (const nlohmann::json& d : score["datasets"]) {
    INFO(d.dump());
    const std::string kind = d["truth"]["kind"], effect = d["truth"]["effect"];
    if (kind == "null") {
      ++nulls;
      CHECK(d["named"] == "");
    }
    if (effect == "fixture_compliance") {
      ++compliance;
      CHECK(d["ranking"][0] == "fixture_compliance");
      CHECK(d["named"] == "fixture_compliance");
      CHECK(d["closure"].get<double>() > 0.5);
      CHECK(d["oracle"]["closure"].get<double>() == d["closure"].get<double>());
    }
  }
  CHECK(nulls == 1);
  CHECK(compliance == 1);

  // Each effect model is recalibrated from the recalibrated model with the effect at 0 and
  // from the base (theory §23.5), and the lower χ²_t (the verdict's measure) kept; the start at
  // the recalibrated model never ends above it in χ², and kept from there with no step beating
  // it, it keeps that point.
  for (const nlohmann::json& d : score["datasets"]) {
    const std::string id = d["id"];
    const nlohmann::json j = read_json(run / "diagnoses" / id / "diagnosis.json");
    const nlohmann::json& models = j["how_far"];
    REQUIRE(models.size() >= 1);
    const nlohmann::json& recal = models[0];
    CHECK(recal["start"] == "base");
    for (std::size_t m = 1; m < models.size(); ++m) {
      const nlohmann::json& g = models[m];
      INFO(id << ": " << g["label"] << " from the " << g["start"] << " model, χ² " << g["chi2"]
              << " against " << recal["chi2"] << ", best step " << g["best_iteration"]
              << ", starts " << g["starts"].dump());
      if (recal["best_iteration"] < 0) {  // the two starts are one, from the base
        CHECK(g["chi2"].get<double>() <= recal["chi2"].get<double>());
        CHECK(g["start"] == "base");
        CHECK(g["starts"].empty());
        continue;
      }
      // Both starts run, the kept one first and the lower in χ²_t (the base only when
      // strictly).
      REQUIRE(g["starts"].size() == 2);
      CHECK(g["starts"][0]["start"] == g["start"]);
      CHECK(g["starts"][0]["start"] != g["starts"][1]["start"]);
      for (const nlohmann::json& s : g["starts"])
        CHECK((s["start"] == "base" || s["start"] == "recalibrated"));
      CHECK(g["starts"][0]["chi2"].get<double>() == g["chi2"].get<double>());
      CHECK(g["starts"][0]["chi2_t"].get<double>() == g["chi2_t"].get<double>());
      const double kept = g["starts"][0]["chi2_t"], other = g["starts"][1]["chi2_t"];
      if (g["start"] == "base")
        CHECK(kept < other);
      else
        CHECK(kept <= other);
      for (const nlohmann::json& s : g["starts"])
        if (s["start"] == "recalibrated") {
          CHECK(s["chi2"].get<double>() <= recal["chi2"].get<double>());
          if (s["best_iteration"] < 0)
            CHECK(s["chi2"].get<double>() == recal["chi2"].get<double>());
        }
      if (g["start"] == "recalibrated" && g["best_iteration"] < 0)
        CHECK(g["overrides"] == recal["overrides"]);
    }
  }
  CHECK(score["score"]["null_false_positive"]["hits"] == 0);
}

}  // namespace
}  // namespace stalk::test
