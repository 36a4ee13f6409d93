// Finished blind tests pooled: two hand-made folders of sealed labels and the score.json their
// report writes, scored as one and counted by hand, and every kind of bad pool refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>

#include <sys/wait.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/sha256.h"
#include "config/document.h"
#include "diagnose/blind_pool.h"
#include "diagnose/blind_score.h"
#include "support.h"

namespace stalk::test {
namespace {

using namespace stalk::diagnose;
namespace fs = std::filesystem;

struct Set {
  std::vector<TruthLabel> labels;
  std::vector<BlindOutcome> outcomes;
  void add(std::string kind, std::string effect, double level, std::string first, std::string named,
           double closure, double oracle_closure) {
    TruthLabel l;
    l.id = "D" + std::to_string(labels.size() + 1);
    l.kind = std::move(kind), l.effect = std::move(effect), l.level = level;
    l.strength = level > 0 ? 1.0 : 0.0;
    labels.push_back(l);
    BlindOutcome o;
    o.id = l.id, o.ranking = {first, "x", "y"};
    o.verdict = named.empty() ? "consistent" : "explained", o.named = std::move(named);
    o.closure = closure, o.oracle = l.kind == "effect", o.oracle_closure = oracle_closure;
    o.oracle_strength = 1.2, o.linear_strength = 0.9;
    outcomes.push_back(o);
  }
};

/// A finished blind test's folder: labels.json and its seal as the blind test writes them, and
/// its report. The k-th dataset's seed is 100 `draws` + k (`draws` the seed unless told), so
/// blind tests of one seed share their datasets' seeds by position, as truth.cpp draws them.
void write_folder(const fs::path& dir, const std::string& diagnosis, std::uint64_t seed,
                  const Set& set, Targets targets = {}, std::uint64_t draws = 0,
                  TruthSettings truth = {}, const std::string& diagnosis_bytes = "") {
  fs::create_directories(dir);
  nlohmann::json labels = nlohmann::json::array();
  for (std::size_t k = 0; k < set.labels.size(); ++k) {
    const TruthLabel& l = set.labels[k];
    labels.push_back({{"id", l.id},
                      {"kind", l.kind},
                      {"effect", l.effect},
                      {"level", l.level},
                      {"strength", l.strength},
                      {"clamped", l.clamped},
                      {"seed", (draws > 0 ? draws : seed) * 100 + k}});
  }
  const std::string text = labels.dump(2) + "\n";
  std::ofstream(dir / "labels.json") << text;
  const std::string hash = base::sha256_hex(text);
  std::ofstream(dir / "labels.sha256") << hash << "  labels.json\n";
  BlindTest b;
  b.name = "blind_" + std::to_string(seed), b.model.name = diagnosis, b.seed = seed;
  b.diagnosis_sha256 = base::sha256_hex(diagnosis_bytes.empty() ? diagnosis : diagnosis_bytes);
  b.truth = std::move(truth), b.targets = targets;
  BlindResult r;
  r.sealed.hash = hash, r.labels = set.labels, r.outcomes = set.outcomes;
  write_blind_report(b, r, score_blind_test(b, r), dir);
}

/// One effect dataset named right and one null.
Set effect_and_null() {
  Set s;
  s.add("effect", "e", 2, "e", "e", 0.8, 1.0);
  s.add("null", "", 0, "e", "", 1.0, 0.0);
  return s;
}

/// The message of the InputError `f` throws ("" when it throws none).
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("finished blind tests pool into one score counted by hand", "[blind]") {
  const fs::path dir = fresh_folder("blind_pool");
  Set a, b;
  a.add("effect", "e", 2, "e", "e", 0.8, 1.0);       // top-1, named, closure ratio 0.8
  a.add("effect", "e", 4, "x", "", 0.0, 0.5);        // missed: ratio 0
  a.add("null", "", 0, "e", "e", 1.0, 0.0);          // a false positive
  a.add("null", "", 0, "e", "", std::nan(""), 0.0);  // no gap above the noise floor
  b.add("effect", "f", 2, "f", "f", 0.9, 0.9);       // ratio 1
  b.add("effect", "f", 1, "x", "", 0.0, 0.5);        // below min_level: not in the targets
  b.add("null", "", 0, "x", "", 1.0, 0.0);
  b.add("null", "", 0, "x", "", 1.0, 0.0);
  b.add("null", "", 0, "x", "", 1.0, 0.0);
  write_folder(dir / "a", "diag", 1, a);
  write_folder(dir / "b", "diag", 2, b);

  const BlindPool pool = read_blind_pool({dir / "a", dir / "b"});
  CHECK(pool.diagnosis == "diag");
  REQUIRE(pool.sources.size() == 2);
  REQUIRE(pool.labels.size() == 9);
  CHECK(pool.labels[0].id == "1/D1");
  CHECK(pool.labels[4].id == "2/D1");
  CHECK(pool.outcomes[4].id == "2/D1");
  CHECK(pool.outcomes[4].named == "f");
  CHECK(std::isnan(pool.outcomes[3].closure));  // null in score.json, NaN again
  CHECK(pool.shared.empty());
  // Each source's own score, and the pool's.
  CHECK(pool.sources[0].score.top1.hits == 1);
  CHECK(pool.sources[0].score.top1.total == 2);
  CHECK(pool.sources[1].score.null_false_positive.total == 3);
  const BlindScore s = score_blind_test(pool.targets, pool.labels, pool.outcomes);
  CHECK(s.top1.hits == 2);
  CHECK(s.top1.total == 3);
  CHECK(s.named.hits == 2);
  CHECK(s.null_false_positive.hits == 1);
  CHECK(s.null_false_positive.total == 5);
  CHECK(s.top1_by_level.at(1.0).total == 1);
  // Closure ratios 0.8, 0 and 1 over the three at 2 SD or more.
  CHECK(s.closure_n == 3);
  STALK_CHECK_REL(s.closure_ratio, 0.6, 1e-12);

  write_pool_report(pool, s, dir / "pool");
  const nlohmann::json j = read_json(dir / "pool" / "score.json");
  CHECK(j["diagnosis"] == "diag");
  CHECK(j["diagnosis_sha256"] == base::sha256_hex("diag"));
  CHECK(j["truth"] == truth_json(TruthSettings{}));
  CHECK(j["sources"].size() == 2);
  CHECK(j["sources"][1]["seed"] == 2);
  CHECK(j["score"]["null_false_positive"]["hits"] == 1);
  CHECK(j["score"]["null_false_positive"]["total"] == 5);
  const Interval ci = clopper_pearson({1, 5});
  CHECK(j["score"]["null_false_positive"]["ci95"][0].get<double>() == ci.low);
  CHECK(j["score"]["null_false_positive"]["ci95"][1].get<double>() == ci.high);
  const std::string md = file_text(dir / "pool" / "report.md");
  CHECK(md.find("20 % (1/5; 95 % CI 1–72 %)") != std::string::npos);
  CHECK(md.find("[2/D1](../b/diagnoses/D1/report.md)") != std::string::npos);
  CHECK(md.find("(../a/report.md) | blind_1 | 1 |") != std::string::npos);
  CHECK(md.find("No two of these share a seed") != std::string::npos);
  CHECK(md.find("The diagnosis file's sha256 is `" + base::sha256_hex("diag").substr(0, 12)) !=
        std::string::npos);

  // A blind test of the same seed shares the calibration and its first four datasets' draws
  // with a (of four datasets); one of another seed whose datasets' seeds are a's, those draws
  // alone. Both are reported.
  write_folder(dir / "c", "diag", 1, b);
  Set b6 = b;
  b6.add("null", "", 0, "x", "", 1.0, 0.0);
  write_folder(dir / "d", "diag", 7, b6, {}, 1);
  const BlindPool same = read_blind_pool({dir / "a", dir / "b", dir / "c", dir / "d"});
  REQUIRE(same.shared.size() == 3);
  CHECK(same.shared[0].find("blind tests 1 and 3") != std::string::npos);
  CHECK(same.shared[0].find("share seed 1, so their calibration, and the specimen draws of 4 "
                            "datasets") != std::string::npos);
  CHECK(same.shared[1].find("blind tests 1 and 4") != std::string::npos);
  CHECK(same.shared[1].find("share the specimen draws of 4 datasets") != std::string::npos);
  CHECK(same.shared[2].find("blind tests 3 and 4") != std::string::npos);
  CHECK(same.shared[2].find("draws of 5 datasets") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a blind test knows its diagnosis by the sha256 of the file's bytes", "[blind]") {
  const fs::path file = kSourceDir / "specimens" / "blind" / "tomato_blind_ci.yaml";
  const BlindTest b = read_blind_test(config::Document::load_file(file),
                                      material::Library(std::vector<fs::path>{}));
  CHECK(b.diagnosis_sha256.size() == 64);
  CHECK(b.diagnosis_sha256 == base::sha256_hex(file_text(b.diagnosis_file)));
  const nlohmann::json truth = truth_json(b.truth);
  CHECK(truth["set"][0] == "specimen.particle.radius=1.1 mm");
  CHECK(truth["toe"].get<double>() == 5e-5);  // 0.05 mm, in metres
  CHECK(truth["specimens"] == 4);
  CHECK(truth["moisture"].empty());
}

TEST_CASE("a pool refuses what it cannot score as one", "[blind]") {
  const fs::path dir = fresh_folder("blind_pool_bad");
  const Set a = effect_and_null();
  write_folder(dir / "a", "diag", 1, a);
  write_folder(dir / "other", "another", 2, a);
  Targets strict;
  strict.top1 = 0.9;
  write_folder(dir / "strict", "diag", 3, a, strict);

  const auto pool = [&](std::vector<fs::path> folders) {
    return input_error([&] { read_blind_pool(folders); });
  };
  CHECK(pool({dir / "missing"}).find("expected the folder of a finished blind test") !=
        std::string::npos);
  CHECK(pool({dir / "a", dir / "other"}).find("'diagnosis': expected the diagnosis of") !=
        std::string::npos);
  CHECK(pool({dir / "a", dir / "strict"}).find("'targets'") != std::string::npos);
  // The same name, another file; the same diagnosis on truths of other settings.
  write_folder(dir / "edited", "diag", 4, a, {}, 0, {}, "diag, edited");
  CHECK(pool({dir / "a", dir / "edited"})
            .find("'diagnosis_sha256': expected the diagnosis file of " + (dir / "a").string() +
                  " (sha256 " + base::sha256_hex("diag").substr(0, 12) + "), found another") !=
        std::string::npos);
  TruthSettings finer;
  finer.set = {"specimen.particle.radius=1.05 mm"};
  write_folder(dir / "finer", "diag", 5, a, {}, 0, finer);
  CHECK(pool({dir / "a", dir / "finer"})
            .find("'truth.set': expected the truth settings of " + (dir / "a").string() +
                  " ([]), found [\"specimen.particle.radius=1.05 mm\"]: a pool scores one truth "
                  "model") != std::string::npos);
  TruthSettings noisier;
  noisier.noise = 0.006;
  write_folder(dir / "noisier", "diag", 6, a, {}, 0, noisier);
  CHECK(pool({dir / "a", dir / "noisier"}).find("'truth.noise': expected") != std::string::npos);
  // Levels measured after a refit make another truth; a score written before that setting
  // existed is one of the linear levels, refit 0.
  TruthSettings refitted;
  refitted.refit = 8;
  write_folder(dir / "refitted", "diag", 9, a, {}, 0, refitted);
  CHECK(pool({dir / "a", dir / "refitted"}).find("'truth.refit': expected") != std::string::npos);
  write_folder(dir / "before_refit", "diag", 10, a);
  {
    nlohmann::json j = read_json(dir / "before_refit" / "score.json");
    REQUIRE(j["truth"].erase("refit") == 1);
    std::ofstream(dir / "before_refit" / "score.json") << j.dump(2);
  }
  CHECK(read_blind_pool({dir / "a", dir / "before_refit"}).sources.size() == 2);
  CHECK(pool({dir / "refitted", dir / "before_refit"}).find("'truth.refit': expected") !=
        std::string::npos);
  CHECK(read_blind_pool({dir / "finer"}).truth["set"][0] == "specimen.particle.radius=1.05 mm");
  // Two seeds of one truth other than the default pool, its lengths alike to 1e-9 (a toe of
  // 0.05 mm and one of 50 µm).
  TruthSettings wet = noisier, wet_um = noisier;
  wet.toe = 0.05e-3, wet_um.toe = 50 * 1e-6;
  REQUIRE(wet.toe != wet_um.toe);
  wet.moisture = wet_um.moisture = {0.7, 0.8};
  write_folder(dir / "wet", "diag", 7, a, {}, 0, wet);
  write_folder(dir / "wet_um", "diag", 8, a, {}, 0, wet_um);
  CHECK(read_blind_pool({dir / "wet", dir / "wet_um"}).sources.size() == 2);
  wet_um.moisture = {0.7, 0.9};
  write_folder(dir / "wet_um", "diag", 8, a, {}, 0, wet_um);
  CHECK(pool({dir / "wet", dir / "wet_um"}).find("'truth.moisture': expected") !=
        std::string::npos);
  CHECK(pool({dir / "a", dir / "a"}).find("found this folder twice") != std::string::npos);
  fs::copy(dir / "a", dir / "copy");
  CHECK(pool({dir / "a", dir / "copy"}).find("a copy would count its datasets twice") !=
        std::string::npos);

  // Labels changed after the seal.
  std::string labels = file_text(dir / "copy" / "labels.json");
  labels.replace(labels.find("\"null\""), 6, "\"effect\"");
  std::ofstream(dir / "copy" / "labels.json") << labels;
  CHECK(pool({dir / "copy"}).find("the labels have changed") != std::string::npos);

  // A score.json that lacks a dataset of the labels, and one written before the diagnosis'
  // name was recorded.
  nlohmann::json j = read_json(dir / "a" / "score.json");
  j["datasets"].erase(1);
  std::ofstream(dir / "a" / "score.json") << j.dump();
  CHECK(pool({dir / "a"}).find("expected the 2 datasets of the sealed labels, found 1") !=
        std::string::npos);
  j = read_json(dir / "strict" / "score.json");
  j["datasets"][1]["id"] = "D9";
  std::ofstream(dir / "strict" / "score.json") << j.dump();
  CHECK(pool({dir / "strict"}).find("expected an outcome for dataset D2") != std::string::npos);
  j = read_json(dir / "other" / "score.json");
  j.erase("diagnosis");
  std::ofstream(dir / "other" / "score.json") << j.dump();
  CHECK(pool({dir / "other"}).find("'diagnosis': expected this key") != std::string::npos);
  const nlohmann::json finer_score = read_json(dir / "finer" / "score.json");
  for (const char* key : {"diagnosis_sha256", "truth"}) {
    j = finer_score;
    j.erase(key);
    std::ofstream(dir / "finer" / "score.json") << j.dump();
    CHECK(pool({dir / "finer"}).find(fmt::format("'{}': expected this key", key)) !=
          std::string::npos);
  }
  fs::remove(dir / "strict" / "score.json");
  CHECK(pool({dir / "strict"}).find("no such file") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a pool names the key of a score.json value of the wrong type", "[blind]") {
  const fs::path dir = fresh_folder("blind_pool_types");
  const Set a = effect_and_null();
  write_folder(dir / "a", "diag", 1, a);
  const nlohmann::json good = read_json(dir / "a" / "score.json");
  const auto with = [&](const std::function<void(nlohmann::json&)>& change) {
    nlohmann::json j = good;
    change(j);
    std::ofstream(dir / "a" / "score.json") << j.dump();
    return input_error([&] { read_blind_pool({dir / "a"}); });
  };
  using J = nlohmann::json;
  CHECK(with([](J& j) { j["datasets"][0]["id"] = 5; }) ==
        (dir / "a" / "score.json").string() +
            ": error: 'datasets[0].id': expected a string, found 5");
  CHECK(with([](J& j) {
          j["datasets"][1]["n"] = 1.7;
        }).find("'datasets[1].n': expected a whole number ≥ 0, found 1.7") != std::string::npos);
  CHECK(with([](J& j) { j["seed"] = -1; }).find("'seed': expected a whole number ≥ 0, found -1") !=
        std::string::npos);
  CHECK(with([](J& j) {
          j["targets"]["top1"] = nullptr;
        }).find("'targets.top1': expected a finite number, found null") != std::string::npos);
  CHECK(with([](J& j) {
          j["targets"] = nullptr;
        }).find("'targets': expected an object, found null") != std::string::npos);
  CHECK(with([](J& j) {
          j["truth"] = "1.1 mm";
        }).find("'truth': expected an object, found \"1.1 mm\"") != std::string::npos);
  CHECK(with([](J& j) {
          j["diagnosis_sha256"] = 3;
        }).find("'diagnosis_sha256': expected a string, found 3") != std::string::npos);
  CHECK(with([](J& j) {
          j["truth"]["noise"] = "low";
        }).find("'truth.noise': expected a finite number, found \"low\"") != std::string::npos);
  CHECK(with([](J& j) {
          j["truth"]["set"][0] = 1;
        }).find("'truth.set[0]': expected a string, found 1") != std::string::npos);
  CHECK(with([](J& j) {
          j["truth"]["moisture"] = {0.5, nullptr};
        }).find("'truth.moisture[1]': expected a number, found null") != std::string::npos);
  CHECK(with([](J& j) { j["truth"].erase("toe"); }).find("'truth.toe': expected this key") !=
        std::string::npos);
  CHECK(with([](J& j) {
          j["truth"]["grit"] = 1;
        }).find("'truth.grit': expected one of the truth settings") != std::string::npos);
  CHECK(with([](J& j) {
          j["datasets"][0]["oracle"] = 5;
        }).find("'datasets[0].oracle': expected an object or null, found 5") != std::string::npos);
  CHECK(with([](J& j) {
          j["datasets"][0]["ranking"][1] = false;
        }).find("'datasets[0].ranking[1]': expected a string, found false") != std::string::npos);
  CHECK(with([](J& j) {
          j["datasets"] = nullptr;
        }).find("'datasets': expected an array, found null") != std::string::npos);
  CHECK(with([](J& j) {
          j["datasets"][1]["id"] = "D1";
        }).find("'datasets[1].id': expected each dataset once, found D1 again") !=
        std::string::npos);
  CHECK(with([](J& j) { j = J::array(); }).find("'(top level)': expected an object") !=
        std::string::npos);
  CHECK(with([](J& j) { j["datasets"][0]["closure"] = nullptr; }).empty());  // null: NaN

  // The command line: the pool may not replace a blind test's own report, nor lie under a file.
  std::ofstream(dir / "a" / "score.json") << good.dump();
  const auto run = [&](const std::string& out) {
    const std::string cmd = fmt::format("{} blind-score {} --out {} > {} 2>&1", STALK_BINARY,
                                        (dir / "a").string(), out, (dir / "log.txt").string());
    return WEXITSTATUS(std::system(cmd.c_str()));
  };
  CHECK(run((dir / "a").string()) == 2);
  CHECK(file_text(dir / "log.txt").find("found a blind test's folder") != std::string::npos);
  CHECK(read_json(dir / "a" / "score.json") == good);
  CHECK(run((dir / "a" / "score.json" / "pool").string()) == 2);
  CHECK(file_text(dir / "log.txt").find("found the file") != std::string::npos);
  CHECK(run((dir / "pool").string()) == 0);
  CHECK(fs::exists(dir / "pool" / "score.json"));
  CHECK(std::distance(fs::directory_iterator(dir / "pool"), fs::directory_iterator()) == 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stalk::test
