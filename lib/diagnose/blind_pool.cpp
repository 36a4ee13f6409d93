#include "diagnose/blind_pool.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/error.h"
#include "io/atomic_file.h"

namespace stalk::diagnose {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

[[noreturn]] void fail(const fs::path& file, const std::string& key, const std::string& message) {
  throw base::InputError({file.string()}, key, message);
}

json read_json(const fs::path& file) {
  if (!fs::is_regular_file(file))
    fail(file, "",
         "expected the score of a finished blind test: no such file (run `stalk blind-test` "
         "into the folder first)");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "", "expected a readable file: it cannot be opened");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    fail(file, "", std::string("expected JSON: ") + e.what());
  }
}

/// score.json's values, each checked for its type: an InputError names the file, the key's
/// path ("datasets[3].oracle.chi2") and what was expected and found.
struct ScoreReader {
  fs::path file;

  static std::string at(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  [[noreturn]] void wrong(const std::string& key, const std::string& expected,
                          const json& found) const {
    fail(file, key, fmt::format("expected {}, found {}", expected, found.dump()));
  }
  const json& member(const json& j, const std::string& path, const std::string& key) const {
    if (!j.is_object()) wrong(path.empty() ? "(top level)" : path, "an object", j);
    if (!j.contains(key))
      fail(file, at(path, key),
           "expected this key (a score.json of an older version: run `stalk blind-test` into "
           "the folder again, which rewrites it without running anything)");
    return j.at(key);
  }
  const json& object(const json& j, const std::string& path, const std::string& key) const {
    const json& v = member(j, path, key);
    if (!v.is_object()) wrong(at(path, key), "an object", v);
    return v;
  }
  const json& array(const json& j, const std::string& path, const std::string& key) const {
    const json& v = member(j, path, key);
    if (!v.is_array()) wrong(at(path, key), "an array", v);
    return v;
  }
  std::string text(const json& j, const std::string& path, const std::string& key) const {
    const json& v = member(j, path, key);
    if (!v.is_string()) wrong(at(path, key), "a string", v);
    return v.get<std::string>();
  }
  std::vector<std::string> texts(const json& j, const std::string& path,
                                 const std::string& key) const {
    std::vector<std::string> r;
    const json& v = array(j, path, key);
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!v[k].is_string()) wrong(fmt::format("{}[{}]", at(path, key), k), "a string", v[k]);
      r.push_back(v[k].get<std::string>());
    }
    return r;
  }
  /// A list of numbers.
  std::vector<double> numbers(const json& j, const std::string& path,
                              const std::string& key) const {
    std::vector<double> r;
    const json& v = array(j, path, key);
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!v[k].is_number()) wrong(fmt::format("{}[{}]", at(path, key), k), "a number", v[k]);
      r.push_back(v[k].get<double>());
    }
    return r;
  }
  /// A whole number ≥ 0.
  std::uint64_t count(const json& j, const std::string& path, const std::string& key) const {
    const json& v = member(j, path, key);
    if (!v.is_number_unsigned()) wrong(at(path, key), "a whole number ≥ 0", v);
    return v.get<std::uint64_t>();
  }
  /// A finite number; with `nullable`, null (NaN: a closure with no gap to close) as well.
  double number(const json& j, const std::string& path, const std::string& key,
                bool nullable = false) const {
    const json& v = member(j, path, key);
    if (nullable && v.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      wrong(at(path, key), nullable ? "a number or null" : "a finite number", v);
    return v.get<double>();
  }

  Targets targets(const json& j) const {
    const json& t = object(j, "", "targets");
    Targets r;
    r.min_level = number(t, "targets", "min_level");
    r.top1 = number(t, "targets", "top1");
    r.top3 = number(t, "targets", "top3");
    r.null_false_positive = number(t, "targets", "null_false_positive");
    r.closure_ratio = number(t, "targets", "closure_ratio");
    return r;
  }

  /// "truth": every key truth_json writes, each a number, or a list of text (set) or of
  /// numbers (the moistures). A score written before `refit` was a setting is one of refit 0.
  json truth(const json& j) const {
    json t = object(j, "", "truth");
    if (!t.contains("refit")) t["refit"] = 0;
    const json keys = truth_json(TruthSettings{});
    for (const auto& [key, value] : keys.items()) {
      if (!value.is_array()) {
        (void)number(t, "truth", key);
      } else if (key == "set") {
        (void)texts(t, "truth", key);
      } else {
        (void)numbers(t, "truth", key);
      }
    }
    for (const auto& [key, value] : t.items())
      if (!keys.contains(key))
        fail(file, "truth." + key, "expected one of the truth settings, found an unknown key");
    return t;
  }

  BlindOutcome outcome(const json& d, const std::string& path) const {
    BlindOutcome o;
    o.id = text(d, path, "id");
    o.ranking = texts(d, path, "ranking");
    o.verdict = text(d, path, "verdict");
    o.named = text(d, path, "named");
    o.strength = number(d, path, "strength", true);
    o.linear_strength = number(d, path, "linear_strength", true);
    o.chi2_base = number(d, path, "chi2_base");
    o.chi2_final = number(d, path, "chi2");
    o.n = static_cast<int>(count(d, path, "n"));
    o.closure = number(d, path, "closure", true);
    const json& oracle = member(d, path, "oracle");
    o.oracle = !oracle.is_null();
    if (o.oracle) {
      const std::string p = at(path, "oracle");
      if (!oracle.is_object()) wrong(p, "an object or null", oracle);
      o.oracle_chi2 = number(oracle, p, "chi2", true);
      o.oracle_closure = number(oracle, p, "closure", true);
      o.oracle_strength = number(oracle, p, "strength", true);
    }
    return o;
  }
};

/// Two truth values alike: numbers to a relative 1e-9 (a length given in mm and one in µm
/// convert to metres that differ in the last digits), lists element by element, text as
/// written.
bool alike(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y));
  }
  if (a.is_array() && b.is_array())
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), alike);
  return a == b;
}

/// The first key, alphabetically, whose value differs between two truth objects of the same
/// keys ("" when none).
std::string first_difference(const json& a, const json& b) {
  for (const auto& [key, value] : a.items())
    if (!alike(value, b.at(key))) return key;
  return "";
}

PoolSource read_source(const fs::path& folder, BlindPool& pool) {
  const ScoreReader in{folder / "score.json"};
  const json j = read_json(in.file);
  PoolSource src;
  src.folder = folder;
  src.name = in.text(j, "", "name");
  src.seed = in.count(j, "", "seed");
  src.hash = in.text(j, "", "labels_sha256");
  const std::string diagnosis = in.text(j, "", "diagnosis");
  src.diagnosis_sha256 = in.text(j, "", "diagnosis_sha256");
  src.truth = in.truth(j);
  const Targets targets = in.targets(j);
  if (pool.sources.empty()) {
    pool.diagnosis = diagnosis, pool.diagnosis_sha256 = src.diagnosis_sha256;
    pool.truth = src.truth, pool.targets = targets;
  } else if (diagnosis != pool.diagnosis) {
    fail(in.file, "diagnosis",
         fmt::format("expected the diagnosis of {} ({}), found {}: a pool scores one diagnosis",
                     pool.sources.front().folder.string(), pool.diagnosis, diagnosis));
  } else if (src.diagnosis_sha256 != pool.diagnosis_sha256) {
    fail(in.file, "diagnosis_sha256",
         fmt::format("expected the diagnosis file of {} (sha256 {}), found another of the same "
                     "name (sha256 {}): the file was edited between the runs; a pool scores one "
                     "diagnosis, so pool each version apart",
                     pool.sources.front().folder.string(), pool.diagnosis_sha256.substr(0, 12),
                     src.diagnosis_sha256.substr(0, 12)));
  } else if (const std::string key = first_difference(pool.truth, src.truth); !key.empty()) {
    fail(in.file, "truth." + key,
         fmt::format("expected the truth settings of {} ({}), found {}: a pool scores one truth "
                     "model; pool the blind tests of each truth apart",
                     pool.sources.front().folder.string(), pool.truth.at(key).dump(),
                     src.truth.at(key).dump()));
  } else if (targets != pool.targets) {
    fail(in.file, "targets",
         fmt::format("expected the targets of {}, found others: a pool scores one set of targets",
                     pool.sources.front().folder.string()));
  }
  try {
    src.labels = open_labels(folder, src.hash);
  } catch (const std::exception& e) {
    throw base::InputError({}, "", e.what());  // the message names labels.json
  }
  std::map<std::string, BlindOutcome> by_id;
  const json& datasets = in.array(j, "", "datasets");
  for (std::size_t k = 0; k < datasets.size(); ++k) {
    const std::string path = fmt::format("datasets[{}]", k);
    BlindOutcome o = in.outcome(datasets[k], path);
    const std::string id = o.id;
    if (!by_id.emplace(id, std::move(o)).second)
      fail(in.file, path + ".id", fmt::format("expected each dataset once, found {} again", id));
  }
  if (by_id.size() != src.labels.size())
    fail(in.file, "datasets",
         fmt::format("expected the {} datasets of the sealed labels, found {}: the blind test is "
                     "unfinished or its score is not of these labels",
                     src.labels.size(), by_id.size()));
  for (const TruthLabel& l : src.labels) {
    const auto it = by_id.find(l.id);
    if (it == by_id.end())
      fail(in.file, "datasets",
           fmt::format("expected an outcome for dataset {} of the sealed labels, found none: the "
                       "blind test is unfinished or its score is not of these labels",
                       l.id));
    src.outcomes.push_back(it->second);
  }
  src.score = score_blind_test(targets, src.labels, src.outcomes);
  return src;
}

/// "blind tests 1 and 3 (A, C) share seed 2, so their calibration, and the specimen draws of 4
/// datasets": a line when the sources are not independent, else "".
std::string shared_line(const BlindPool& pool, std::size_t a, std::size_t b) {
  const PoolSource& x = pool.sources[a];
  const PoolSource& y = pool.sources[b];
  int n = 0;  // datasets of y with a seed of x's
  for (const TruthLabel& l : y.labels)
    n += std::any_of(x.labels.begin(), x.labels.end(),
                     [&](const TruthLabel& m) { return l.seed == m.seed; });
  if (x.seed != y.seed && n == 0) return "";
  return fmt::format(
      "blind tests {} and {} ({}, {}) share {}the specimen draws of {} dataset{}: their datasets "
      "are not independent",
      a + 1, b + 1, x.folder.string(), y.folder.string(),
      x.seed == y.seed ? fmt::format("seed {}, so their calibration, and ", x.seed) : "", n,
      n == 1 ? "" : "s");
}

}  // namespace

BlindPool read_blind_pool(const std::vector<fs::path>& folders) {
  BlindPool pool;
  for (const fs::path& folder : folders) {
    if (!fs::is_directory(folder))
      fail(folder, "", "expected the folder of a finished blind test, found no folder");
    for (const PoolSource& s : pool.sources)
      if (fs::equivalent(s.folder, folder))
        fail(folder, "", "expected each blind test once, found this folder twice");
    pool.sources.push_back(read_source(folder, pool));
    const PoolSource& src = pool.sources.back();
    const std::size_t last = pool.sources.size() - 1;
    for (std::size_t k = 0; k < last; ++k) {
      if (pool.sources[k].hash == src.hash)
        fail(folder / "labels.json", "",
             fmt::format("expected each blind test once, found the labels of {} again (sha256 "
                         "{}): a copy would count its datasets twice",
                         pool.sources[k].folder.string(), src.hash));
      const std::string line = shared_line(pool, k, last);
      if (!line.empty()) pool.shared.push_back(line);
    }
    const std::string prefix = fmt::format("{}/", pool.sources.size());
    for (std::size_t k = 0; k < src.labels.size(); ++k) {
      pool.labels.push_back(src.labels[k]);
      pool.labels.back().id = prefix + src.labels[k].id;
      pool.outcomes.push_back(src.outcomes[k]);
      pool.outcomes.back().id = prefix + src.outcomes[k].id;
    }
  }
  return pool;
}

void write_pool_report(const BlindPool& pool, const BlindScore& s, const fs::path& out) {
  std::string md = fmt::format("# Blind tests of diagnosis {}, pooled\n\n", pool.diagnosis);
  md += fmt::format(
      "{} blind tests, {} datasets; a dataset's id is its blind test's number and its own id. "
      "The diagnosis file's sha256 is `{}` and the truth settings are `{}` (lengths in "
      "metres) in every one. Blind tests of different seeds draw their calibration and their "
      "datasets' specimens independently.{}\n\n",
      pool.sources.size(), pool.labels.size(), pool.diagnosis_sha256.substr(0, 12),
      pool.truth.dump(),
      pool.shared.empty()
          ? std::string(" No two of these share a seed or a dataset's seed.")
          : fmt::format("\n\n**Not independent:** {}.", fmt::join(pool.shared, "; ")));
  md +=
      "| # | folder | blind test | seed | labels sha256 | datasets | top-1 | null false "
      "positives |\n|---|---|---|---|---|---|---|---|\n";
  const auto count = [](const Rate& r) {
    return r.total > 0 ? fmt::format("{}/{}", r.hits, r.total) : std::string("—");
  };
  json sources = json::array();
  std::vector<std::string> reports;
  for (std::size_t k = 0; k < pool.sources.size(); ++k) {
    const PoolSource& src = pool.sources[k];
    const fs::path rel = fs::relative(fs::absolute(src.folder), fs::absolute(out));
    md += fmt::format("| {} | [{}]({}) | {} | {} | `{}` | {} | {} | {} |\n", k + 1,
                      src.folder.string(), (rel / "report.md").generic_string(), src.name, src.seed,
                      src.hash.substr(0, 12), src.labels.size(), count(src.score.top1),
                      count(src.score.null_false_positive));
    for (const TruthLabel& l : src.labels)
      reports.push_back((rel / "diagnoses" / l.id / "report.md").generic_string());
    sources.push_back({{"folder", src.folder.string()},
                       {"name", src.name},
                       {"seed", src.seed},
                       {"labels_sha256", src.hash},
                       {"datasets", src.labels.size()},
                       {"score", score_json(src.score)}});
  }
  md += "\n" + score_markdown(pool.targets, s);
  md += confusion_markdown(s);
  md += datasets_markdown(pool.labels, pool.outcomes, reports);
  const json j{{"diagnosis", pool.diagnosis}, {"diagnosis_sha256", pool.diagnosis_sha256},
               {"truth", pool.truth},         {"sources", sources},
               {"shared", pool.shared},       {"targets", targets_json(pool.targets)},
               {"score", score_json(s)},      {"confusion", confusion_json(s)}};
  std::string score = j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
  fs::create_directories(out);
  io::write_atomic_all(
      {{out / "report.md", std::move(md)}, {out / "score.json", std::move(score)}});
}

}  // namespace stalk::diagnose
