// Several finished blind tests of one diagnosis scored as one (docs/theory.md §24.4): each
// folder's sealed labels, checked against its labels.sha256 and its score.json, and the
// outcomes score.json records, pooled into one set of datasets and scored as a blind test
// scores its own. A blind test draws its calibration specimens and each dataset's specimens
// from its seed, so blind tests of different seeds are independent samples and the pool's
// intervals are the narrower for them; sources that share a seed share their calibration and
// the draws of datasets at the same place in their lists, which the pool reports.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnose/blind.h"
#include "diagnose/blind_score.h"

namespace stalk::diagnose {

/// One blind test of the pool, as its score.json gives it.
struct PoolSource {
  std::filesystem::path folder;
  std::string name;  ///< the blind test's
  std::uint64_t seed = 0;
  std::string hash;  ///< labels.sha256
  std::string diagnosis_sha256;
  nlohmann::json truth;  ///< truth_json of its truth settings
  std::vector<TruthLabel> labels;
  std::vector<BlindOutcome> outcomes;  ///< in the labels' order
  BlindScore score;                    ///< of this blind test alone
};

struct BlindPool {
  std::string diagnosis;         ///< the diagnosis every source ran, by name ...
  std::string diagnosis_sha256;  ///< ... and by its file's bytes
  nlohmann::json truth;          ///< the truth settings, the same in every source
  Targets targets;               ///< the same in every source
  std::vector<PoolSource> sources;
  /// Every source's datasets in the order given, each id prefixed by its source's number
  /// ("2/D07").
  std::vector<TruthLabel> labels;
  std::vector<BlindOutcome> outcomes;
  /// One line per pair of sources whose seeds, or datasets' seeds, are the same: their datasets
  /// are not independent.
  std::vector<std::string> shared;
};

/// Reads the finished blind tests in `folders`: base::InputError (exit 2), naming the file and
/// the key, for a folder without score.json, a value of the wrong type, labels that no longer
/// match their seal, outcomes that are not one for each dataset of the labels, a folder or its
/// sealed labels given twice, or sources of different diagnoses (by name or by the sha256 of
/// the file), truth settings or targets.
BlindPool read_blind_pool(const std::vector<std::filesystem::path>& folders);

/// Writes report.md (the sources, the pooled score, every dataset) and score.json into `out`,
/// both made in full and written under temporary names before either replaces its target.
void write_pool_report(const BlindPool& pool, const BlindScore& s,
                       const std::filesystem::path& out);

}  // namespace stalk::diagnose
