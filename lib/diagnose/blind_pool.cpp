#include "diagnose/blind_pool.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>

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
  std::ifstream in(file, std::ios::binary);
  if (!in)
    fail(file, "",
         "expected the score of a finished blind test: no such file (run `stalk blind-test` "
         "into the folder first)");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    fail(file, "", std::string("expected JSON: ") + e.what());
  }
}

/// The member `key` of `j`: an InputError naming `path`.`key` when it is missing.
const json& member(const json& j, const std::string& key, const fs::path& file,
                   const std::string& path) {
  const std::string at = path.empty() ? key : path + "." + key;
  if (!j.is_object() || !j.contains(key))
    fail(file, at,
         "expected this key (a score.json of an older version: run `stalk blind-test` "
         "into the folder again, which rewrites it without running anything)");
  return j.at(key);
}

/// A number, NaN where score.json has null (a closure with no gap to close).
double number(const json& j, const std::string& key, const fs::path& file,
              const std::string& path) {
  const json& v = member(j, key, file, path);
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) fail(file, path + "." + key, "expected a number, found " + v.dump());
  return v.get<double>();
}

Targets read_targets(const json& j, const fs::path& file) {
  const json& t = member(j, "targets", file, "");
  Targets r;
  r.min_level = number(t, "min_level", file, "targets");
  r.top1 = number(t, "top1", file, "targets");
  r.top3 = number(t, "top3", file, "targets");
  r.null_false_positive = number(t, "null_false_positive", file, "targets");
  r.closure_ratio = number(t, "closure_ratio", file, "targets");
  return r;
}

bool same(const Targets& a, const Targets& b) {
  return a.min_level == b.min_level && a.top1 == b.top1 && a.top3 == b.top3 &&
         a.null_false_positive == b.null_false_positive && a.closure_ratio == b.closure_ratio;
}

BlindOutcome read_outcome(const json& d, const fs::path& file, const std::string& path) {
  BlindOutcome o;
  o.id = member(d, "id", file, path).get<std::string>();
  o.ranking = member(d, "ranking", file, path).get<std::vector<std::string>>();
  o.verdict = member(d, "verdict", file, path).get<std::string>();
  o.named = member(d, "named", file, path).get<std::string>();
  o.strength = number(d, "strength", file, path);
  o.linear_strength = number(d, "linear_strength", file, path);
  o.chi2_base = number(d, "chi2_base", file, path);
  o.chi2_final = number(d, "chi2", file, path);
  o.n = member(d, "n", file, path).get<int>();
  o.closure = number(d, "closure", file, path);
  const json& oracle = member(d, "oracle", file, path);
  o.oracle = !oracle.is_null();
  if (o.oracle) {
    o.oracle_chi2 = number(oracle, "chi2", file, path + ".oracle");
    o.oracle_closure = number(oracle, "closure", file, path + ".oracle");
    o.oracle_strength = number(oracle, "strength", file, path + ".oracle");
  }
  return o;
}

PoolSource read_source(const fs::path& folder, BlindPool& pool) {
  const fs::path file = folder / "score.json";
  const json j = read_json(file);
  PoolSource src;
  src.folder = folder;
  src.name = member(j, "name", file, "").get<std::string>();
  src.seed = member(j, "seed", file, "").get<std::uint64_t>();
  src.hash = member(j, "labels_sha256", file, "").get<std::string>();
  const std::string diagnosis = member(j, "diagnosis", file, "").get<std::string>();
  const Targets targets = read_targets(j, file);
  if (pool.sources.empty()) {
    pool.diagnosis = diagnosis, pool.targets = targets;
  } else if (diagnosis != pool.diagnosis) {
    fail(file, "diagnosis",
         fmt::format("expected the diagnosis of {} ({}), found {}: a pool scores one diagnosis",
                     pool.sources.front().folder.string(), pool.diagnosis, diagnosis));
  } else if (!same(targets, pool.targets)) {
    fail(file, "targets",
         fmt::format("expected the targets of {}, found others: a pool scores one set of targets",
                     pool.sources.front().folder.string()));
  }
  try {
    src.labels = open_labels(folder, src.hash);
  } catch (const base::InputError&) {
    throw;
  } catch (const std::exception& e) {
    fail(folder / "labels.json", "", e.what());
  }
  std::map<std::string, BlindOutcome> by_id;
  const json& datasets = member(j, "datasets", file, "");
  for (std::size_t k = 0; k < datasets.size(); ++k) {
    BlindOutcome o = read_outcome(datasets[k], file, fmt::format("datasets[{}]", k));
    by_id.emplace(o.id, std::move(o));
  }
  for (const TruthLabel& l : src.labels) {
    const auto it = by_id.find(l.id);
    if (it == by_id.end())
      fail(file, "datasets",
           fmt::format("expected an outcome for dataset {} of the sealed labels, found none: the "
                       "blind test is unfinished or its score is not of these labels",
                       l.id));
    src.outcomes.push_back(it->second);
  }
  src.score = score_blind_test(targets, src.labels, src.outcomes);
  return src;
}

}  // namespace

BlindPool read_blind_pool(const std::vector<fs::path>& folders) {
  BlindPool pool;
  for (const fs::path& folder : folders) {
    if (!fs::is_directory(folder))
      fail(folder, "", "expected the folder of a finished blind test, found none");
    for (const PoolSource& s : pool.sources)
      if (fs::equivalent(s.folder, folder))
        fail(folder, "", "expected each blind test once, found this folder twice");
    try {
      pool.sources.push_back(read_source(folder, pool));
    } catch (const json::exception& e) {
      fail(folder / "score.json", "",
           std::string("expected the score.json that `stalk blind-test` writes: ") + e.what());
    }
    const PoolSource& src = pool.sources.back();
    for (std::size_t k = 0; k + 1 < pool.sources.size(); ++k)
      if (pool.sources[k].hash == src.hash)
        fail(folder / "labels.json", "",
             fmt::format("expected each blind test once, found the labels of {} again (sha256 {}): "
                         "a copy would count its datasets twice",
                         pool.sources[k].folder.string(), src.hash));
    const std::string prefix = fmt::format("{}/", pool.sources.size());
    for (std::size_t k = 0; k + 1 < pool.sources.size(); ++k) {
      const PoolSource& other = pool.sources[k];
      int same_seed = 0;  // datasets of this source with a seed of the other's
      for (const TruthLabel& a : src.labels)
        same_seed += std::any_of(other.labels.begin(), other.labels.end(),
                                 [&](const TruthLabel& b) { return a.seed == b.seed; });
      if (other.seed == src.seed || same_seed > 0)
        pool.shared.push_back(fmt::format(
            "blind tests {} and {} ({}, {}) share {}the specimen draws of {} datasets: their "
            "datasets are not independent",
            k + 1, pool.sources.size(), other.folder.string(), folder.string(),
            other.seed == src.seed ? fmt::format("seed {}, so their calibration, and ", src.seed)
                                   : std::string(),
            same_seed));
    }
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
  fs::create_directories(out);
  std::string md = fmt::format("# Blind tests of diagnosis {}, pooled\n\n", pool.diagnosis);
  md += fmt::format(
      "{} blind tests, {} datasets; a dataset's id is its blind test's number and its own id. "
      "Blind tests of different seeds draw their calibration and their datasets' specimens "
      "independently.{}\n\n",
      pool.sources.size(), pool.labels.size(),
      pool.shared.empty()
          ? std::string(" No two of these share a seed or a dataset's seed.")
          : fmt::format("\n\n**Not independent:** {}.", fmt::join(pool.shared, "; ")));
  md +=
      "| # | folder | blind test | seed | labels sha256 | datasets | top-1 | null false "
      "positives |\n|---|---|---|---|---|---|---|---|\n";
  json sources = json::array();
  std::vector<std::string> reports;
  for (std::size_t k = 0; k < pool.sources.size(); ++k) {
    const PoolSource& src = pool.sources[k];
    const fs::path rel = fs::relative(fs::absolute(src.folder), fs::absolute(out));
    const auto rate = [](const Rate& r) {
      return r.total > 0 ? fmt::format("{}/{}", r.hits, r.total) : std::string("—");
    };
    md += fmt::format("| {} | [{}]({}) | {} | {} | `{}` | {} | {} | {} |\n", k + 1,
                      src.folder.string(), (rel / "report.md").generic_string(), src.name, src.seed,
                      src.hash.substr(0, 12), src.labels.size(), rate(src.score.top1),
                      rate(src.score.null_false_positive));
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
  md += datasets_markdown(pool.labels, pool.outcomes, reports);
  const json j{
      {"diagnosis", pool.diagnosis},
      {"sources", sources},
      {"shared", pool.shared},
      {"targets", targets_json(pool.targets)},
      {"score", score_json(s)},
      {"confusion", {{"truths", s.truths}, {"outcomes", s.outcomes}, {"counts", s.confusion}}}};
  io::write_atomic(out / "report.md", md);
  io::write_atomic(out / "score.json", j.dump(2) + "\n");
}

}  // namespace stalk::diagnose
