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
// outcome (the effect named, or consistent, unexplained, undetermined). Every overall rate
// carries its exact (Clopper–Pearson) 95 % interval (the per-level ones in score.json too):
// with a handful of datasets a rate's point value says little about whether its target is met.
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

/// The exact two-sided interval (Clopper & Pearson 1934, Biometrika 26: 404–413) of a rate at
/// `confidence`: p_lo = B⁻¹(α/2; x, n − x + 1) (0 for x = 0), p_hi = B⁻¹(1 − α/2; x + 1, n − x)
/// (1 for x = n), α = 1 − confidence, B⁻¹ the beta quantile; [0, 1] over no datasets.
struct Interval {
  double low = 0.0, high = 1.0;
};
Interval clopper_pearson(const Rate& r, double confidence = 0.95);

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

/// The score of `outcomes` (in the order of `labels`) against `targets`.
BlindScore score_blind_test(const Targets& targets, const std::vector<TruthLabel>& labels,
                            const std::vector<BlindOutcome>& outcomes);
inline BlindScore score_blind_test(const BlindTest& b, const BlindResult& r) {
  return score_blind_test(b.targets, r.labels, r.outcomes);
}

nlohmann::json blind_json(const BlindTest& b, const BlindResult& r, const BlindScore& s);

/// score.json's "truth": every setting of the truth models (TruthSettings), by its key.
nlohmann::json truth_json(const TruthSettings& t);
/// score.json's "targets" and "score" (every rate, per level too, with its interval).
nlohmann::json targets_json(const Targets& t);
nlohmann::json score_json(const BlindScore& s);
/// score.json's "confusion": truths, outcomes and the counts of each pair.
nlohmann::json confusion_json(const BlindScore& s);

/// report.md's section "Score": every overall rate with its interval, then per level.
std::string score_markdown(const Targets& t, const BlindScore& s);
/// report.md's section "Confusion matrix".
std::string confusion_markdown(const BlindScore& s);

/// Writes report.md and score.json into `out`.
void write_blind_report(const BlindTest& b, const BlindResult& r, const BlindScore& s,
                        const std::filesystem::path& out);

/// report.md's section "Datasets": one row per dataset, its id linked to `reports`[k].
std::string datasets_markdown(const std::vector<TruthLabel>& labels,
                              const std::vector<BlindOutcome>& outcomes,
                              const std::vector<std::string>& reports);

/// The score in a few lines, for the terminal.
std::string score_lines(const Targets& t, const BlindScore& s);
inline std::string score_lines(const BlindTest& b, const BlindScore& s) {
  return score_lines(b.targets, s);
}

}  // namespace stalk::diagnose
