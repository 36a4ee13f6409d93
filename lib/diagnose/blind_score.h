// The blind test's score (docs/theory.md §24.4) and its report: report.md and score.json.
//   top-1, top-3   the true effect first, or among the first three, of the attribution's
//                  ranking (effect datasets at min_level SDs or more; per level as well)
//   named          the verdict names the true effect
//   null false positives   null datasets whose verdict names an effect
//   unexplained recall     outside datasets whose verdict is "unexplained"
//   closure ratio  the reported model's gap closure over the oracle's (the model recalibrated
//                  with the true effect), mean over the effect datasets at min_level or more
//                  whose oracle closes some of the gap
//   strength error |s − s_true|/s_true of the oracle's recalibrated strength and of the
//                  attribution's linear ŝ, median over the same datasets
// The confusion matrix counts each truth (effect, none, outside effect) against the verdict's
// outcome (the effect named, or consistent, unexplained, undetermined).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnose/blind.h"

namespace stalk::diagnose {

struct Rate {
  int hits = 0, total = 0;
  double value() const { return total > 0 ? static_cast<double>(hits) / total : 0.0; }
};

struct BlindScore {
  Rate top1, top3, named, null_false_positive, unexplained, outside_named;
  std::map<double, Rate> top1_by_level, top3_by_level, named_by_level;
  double closure_ratio = 0.0, closure_ratio_median = 0.0;
  int closure_n = 0;
  double strength_error = 0.0, linear_strength_error = 0.0;  ///< medians
  int strength_n = 0;
  std::vector<std::string> truths, outcomes;  ///< the confusion matrix's rows and columns
  std::vector<std::vector<int>> confusion;
  bool top1_met = false, top3_met = false, null_met = false, closure_met = false;
  bool all_met() const { return top1_met && top3_met && null_met && closure_met; }
};

BlindScore score_blind_test(const BlindTest& b, const BlindResult& r);

nlohmann::json blind_json(const BlindTest& b, const BlindResult& r, const BlindScore& s);

/// Writes report.md and score.json into `out`.
void write_blind_report(const BlindTest& b, const BlindResult& r, const BlindScore& s,
                        const std::filesystem::path& out);

/// The score in a few lines, for the terminal.
std::string score_lines(const BlindTest& b, const BlindScore& s);

}  // namespace stalk::diagnose
