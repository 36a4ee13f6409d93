// The diagnosis, run (docs/theory.md §23): every model run goes through the study runner.
//
//   signatures/  the base model, each absorbed parameter at p (1 + h), each effect at its
//                reference strength, the particles × k of `resolution`, then each effect at
//                its further `signature_strengths`, in every load case (and replicate):
//                computed once per
//                base model, reused by any diagnosis that names the same folder (resume).
//   recalibrate/ the model recalibrated, and with each top effect added, by trust-region
//                Gauss–Newton (recalibrate.h): the recalibrated model (model0) from the base
//                with the signatures' linear model; each effect model twice, from the
//                recalibrated one with the effect at 0 (model<m>) and from the base
//                (model<m>_from_base), the lower χ²_t kept; each with `iterations` further steps
//                from the sensitivities computed again at the best point; then the base
//                parameters alone again from each effect model's best point, the effect removed
//                (model0_from_model<m>), the lowest χ²_t kept as the recalibrated model. The gap
//                after is the simulated one of the best point, not a prediction.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "diagnose/attribution.h"
#include "diagnose/diagnosis.h"
#include "diagnose/gap.h"

namespace stalk::diagnose {

/// One recalibration of an effect model: the model it started from, its χ², χ²_t and best
/// step.
struct StartRun {
  std::string start;
  double chi2 = 0.0, chi2_t = 0.0;
  int best_iteration = 0;
};

/// A model run in full: its overrides per load case and the rows of its gap.
struct ModelGap {
  std::string label;  ///< "base", "recalibrated", "recalibrated + weak_interface"
  int effect = -1;    ///< index in Diagnosis::effects, −1 for none
  double strength = 0.0;
  int parameters = 0;  ///< k of AICc/BIC: parameters fitted to the data
  std::vector<std::vector<std::string>> overrides;  ///< per load case, after the base model's
  std::vector<GapRow> rows;
  std::vector<std::filesystem::path> runs;  ///< per load case, its (first replicate's) folder
  double chi2 = 0.0, chi2_held_out = 0.0;
  double chi2_t = 0.0, chi2_t_held_out = 0.0;  ///< of the normal scores (chi_square_t): the tests'
  int n = 0, n_held_out = 0;
  double aicc = 0.0, bic = 0.0;
  double closure = 0.0, closure_held_out = 0.0;  ///< against the base model
  Eigen::VectorXd parameters_log;    ///< δ ln p of the absorbed parameters (empty: base)
  std::vector<double> chi2_history;  ///< χ² of the calibration rows at each point run, in order
                                     ///< (a step's retries included)
  std::string start = "base";        ///< the model the steps started from: base, recalibrated
  /// The model's recalibrations from each start, the one kept first (empty: one run).
  std::vector<StartRun> starts;
  int best_iteration = 0;  ///< the step whose point is kept (−1: the start itself)
  /// The sensitivities per ln p of every absorbed parameter over the calibration rows, in the
  /// SEs of the point they were run at (not whitened), the latest run at the best point or at
  /// an earlier one; empty where none was run. An effect model recalibrated from this one
  /// starts with them (DiagnosisResult::base_jacobian where empty).
  Eigen::MatrixXd jacobian;
};

struct DiagnosisResult {
  ModelGap base;
  std::vector<nlohmann::json> breaks;  ///< per load case, the base run's summary "breaks"
  std::vector<int> attribution_rows;   ///< rows of the base gap the attribution uses
  std::vector<std::string> absorb_labels, effect_names;
  std::vector<std::string> effect_notes;  ///< per effect: why it does not apply ("" if it does)
  Attribution attribution;
  /// §23.3's J (per ln p of every absorbed parameter) and S (per unit strength of each effect)
  /// over the attribution rows, in the table's SEs, not whitened.
  Eigen::MatrixXd base_jacobian, base_signatures;
  /// B of the quadratic signatures (signature_strengths), as base_signatures (empty: linear).
  Eigen::MatrixXd base_curvature;
  std::vector<ModelGap> confirmed;  ///< recalibrated, then with each top effect
  std::vector<bool> active;         ///< per absorbed parameter: any row feels it
  /// Per load case and quantity, the resolution shift d of the base model, s_d = |d|
  /// (resolution_shift in evaluate.h; empty without `resolution`).
  std::vector<std::vector<double>> resolution_shift;
  /// The verdict on the models run (theory §23.5): undetermined, consistent, explained, partly
  /// explained or unexplained, with the effect named (index in Diagnosis::effects, or −1) and
  /// the line that says it.
  std::string verdict;
  int named = -1;
  std::string verdict_text;
  /// The held-out load cases against the recalibrated model (and the named effect's): "" when
  /// none is held out, else whether they are within the noise, P(χ²_n > χ²_held out).
  std::string held_out;
  std::vector<std::string> notes;
};

struct DiagnosisControl {
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(const std::string& stage, int runs)> on_stage;
  std::function<void(const study::RunRecord&, int done, int total)> on_run;
  std::string command = "stalk diagnose";  ///< named by the interrupt's message, to resume
};

/// Runs the diagnosis into `out`; std::runtime_error when interrupted (run again to resume) or
/// when the base model's runs fail.
DiagnosisResult run_diagnosis(const Diagnosis& d, const material::Library& library,
                              const std::filesystem::path& out, const DiagnosisControl& control);

/// Effect e (index in Diagnosis::effects) added to the model and recalibrated as stage 3
/// recalibrates an effect model, from the recalibrated model (res.confirmed.front(): the one
/// the verdict tested, which may have come from an effect model's point, where stage 3's effect
/// models started at the recalibration from the base) into `folder` and from the base into
/// `folder`/from_base, the lower χ²_t kept: what a user told the effect would run.
ModelGap recalibrate_with(const Diagnosis& d, const material::Library& library,
                          const DiagnosisResult& res, int e, const std::filesystem::path& folder,
                          const DiagnosisControl& control);

}  // namespace stalk::diagnose
