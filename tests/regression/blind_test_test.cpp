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

#include <sys/wait.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/sha256.h"
#include "diagnose/effects.h"
#include "support.h"

namespace stalk::test {
namespace {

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
  // it, it keeps that point. The recalibrated model is recalibrated again from each effect
  // model's best point with the effect removed, and the lowest χ²_t kept.
  for (const nlohmann::json& d : score["datasets"]) {
    const std::string id = d["id"];
    const nlohmann::json j = read_json(run / "diagnoses" / id / "diagnosis.json");
    const nlohmann::json& models = j["how_far"];
    REQUIRE(models.size() >= 1);
    const nlohmann::json& recal = models[0];
    INFO(id << ": the recalibrated model from the " << recal["start"] << " model, starts "
            << recal["starts"].dump());
    // The recalibration from the base: the model itself, or the entry of its starts.
    double from_base = recal["chi2"];
    int from_base_step = recal["best_iteration"];
    if (recal["starts"].empty()) {
      CHECK(recal["start"] == "base");
    } else {
      // One from the base, one from each effect model that moved to a point of its own.
      CHECK(recal["starts"].size() >= 2);
      CHECK(recal["starts"].size() <= models.size());
      CHECK(recal["starts"][0]["start"] == recal["start"]);
      CHECK(recal["starts"][0]["chi2_t"].get<double>() == recal["chi2_t"].get<double>());
      int n_base = 0;
      for (std::size_t k = 0; k < recal["starts"].size(); ++k) {
        const nlohmann::json& s = recal["starts"][k];
        if (s["start"] == "base") {
          ++n_base, from_base = s["chi2"], from_base_step = s["best_iteration"];
        } else {
          CHECK(s["start"].get<std::string>().rfind("recalibrated + ", 0) == 0);
        }
        if (k == 0) continue;
        if (recal["start"] == "base")
          CHECK(recal["chi2_t"].get<double>() <= s["chi2_t"].get<double>());
        else
          CHECK(recal["chi2_t"].get<double>() < s["chi2_t"].get<double>());
      }
      CHECK(n_base == 1);
    }
    if (d["named"] != "")
      for (std::size_t m = 1; m < models.size(); ++m)
        if (models[m]["label"] == "recalibrated + " + d["named"].get<std::string>())
          CHECK(models[m]["chi2_t"].get<double>() < recal["chi2_t"].get<double>());
    for (std::size_t m = 1; m < models.size(); ++m) {
      const nlohmann::json& g = models[m];
      INFO(id << ": " << g["label"] << " from the " << g["start"] << " model, χ² " << g["chi2"]
              << " against " << from_base << ", best step " << g["best_iteration"] << ", starts "
              << g["starts"].dump());
      if (from_base_step < 0) {  // the two starts are one, from the base
        CHECK(g["chi2"].get<double>() <= from_base);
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
          CHECK(s["chi2"].get<double>() <= from_base);
          if (s["best_iteration"] < 0) CHECK(s["chi2"].get<double>() == from_base);
        }
      if (recal["start"] == "base" && g["start"] == "recalibrated" && g["best_iteration"] < 0)
        CHECK(g["overrides"] == recal["overrides"]);
    }
  }
  CHECK(score["score"]["null_false_positive"]["hits"] == 0);

  // `stalk blind-score` of the one blind test gives its score; a copy of it pooled beside it
  // would count each dataset twice and is refused (exit 2), and nothing is written.
  const std::string pool =
      fmt::format("{} blind-score {} --out {} > {} 2>&1", STALK_BINARY, run.string(),
                  (out / "pool").string(), (out / "pool.txt").string());
  REQUIRE(std::system(pool.c_str()) == 0);
  const nlohmann::json pooled = read_json(out / "pool" / "score.json");
  CHECK(pooled["diagnosis"] == score["diagnosis"]);
  CHECK(pooled["score"] == score["score"]);
  std::filesystem::create_directories(out / "copy");
  for (const char* f : {"labels.json", "labels.sha256", "score.json"})
    std::filesystem::copy_file(run / f, out / "copy" / f);
  const std::string twice =
      fmt::format("{} blind-score {} {} --out {} > {} 2>&1", STALK_BINARY, run.string(),
                  (out / "copy").string(), (out / "twice").string(), (out / "twice.txt").string());
  CHECK(WEXITSTATUS(std::system(twice.c_str())) == 2);
  CHECK(file_text(out / "twice.txt").find("a copy would count its datasets twice") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out / "twice"));
}

}  // namespace
}  // namespace stalk::test
