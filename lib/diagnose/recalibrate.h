// Recalibration of a model against the calibration load cases' rows (docs/theory.md §23.5): a
// trust-region Gauss–Newton (Levenberg–Marquardt) on the active absorbed parameters' ln p_j and
// the effect's strength s, in scaled coordinates (trust_region.h: 1 is half the permitted range,
// ln 3 of ln p, (s_max − s_min)/2 of s).
//
// The linear model at the base is §23.3's (the signatures: J, S_e, r); at the recalibrated
// model (an effect model's start) it is its r, its latest J and §23.3's S_e; r and A are
// whitened by the rows of the point they are at (gap.h). Each step solves
// min |r − A δ| within |δ| ≤ Δ on the singular values ≥ 1 (trust_region_step), keeps every
// |ln p_j| ≤ ln 3 and s in its range (s at a bound is fixed there and the parameters solved
// again), and runs the model there in every load case (step<k>):
//   - a point that beats the best so far (with every row: a run without a value is no fit)
//     becomes the best; with ρ the χ² drop run over the drop predicted, Δ doubles (up to 4)
//     when ρ > 0.75 and the step reached Δ, and falls to |δ|/2 when ρ < 0.25. Unless it was
//     the last of the `iterations` + 1 steps, the sensitivities are run there (each active
//     parameter at ln(1 + h_j) more, the effect at s_e more, or less as far as its range
//     allows, at the top of its range; step<k>_sensitivities) and the next step solved;
//   - a point that does not is not stepped from: Δ falls to |δ|/4 and the step is solved
//     again from the best point's linear model (step<k>_retry<r>), up to 3 times.
// With no estimate of the effect's strength (its signature did not apply), the first step
// puts s at the effect's reference. The steps start from `from` (the recalibrated model, the
// effect at s = 0: the same model, nested) or from the base model. The result is the best
// point run, or the start itself (best_iteration −1) when none beat it, so a model never ends
// above the model it started from in χ². An effect model is recalibrated from both starts
// (runner.h), and the better kept. The recalibrated model is also recalibrated from a given
// point `at` (an effect model's best parameters with the effect removed): the point is run
// (step0) and linearised, then iterations + 1 steps are solved from it; the result never ends
// above that point, but may above the base (runner.h keeps the better recalibration).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "diagnose/evaluate.h"

namespace stalk::diagnose {

struct RecalibrationStart {
  std::string label;
  int effect = -1;  ///< index in Diagnosis::effects, −1: none
  /// The first step's s where `signature` is empty (no estimate: the effect's reference).
  double strength = 0.0;
  std::vector<bool> active;  ///< per absorbed parameter: moves
  int parameters = 0;        ///< k of AICc and BIC: the rank ρ of the base sensitivities (+ 1)
  /// The point the steps start from, with the effect at 0 (nullptr: the base model); it must
  /// outlive the call.
  const ModelGap* from = nullptr;
  /// The linear model at that point over the calibration rows, whitened by its rows: J (per
  /// ln p of every absorbed parameter), r, and the effect's S_e (per unit s; empty: none or no
  /// estimate). At the base §23.3's; at a recalibrated model its r, its latest J (§23.3's
  /// where it ran none) and §23.3's S_e.
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd residual, signature;
  /// A point of the base parameters alone (δ ln p of each absorbed one; empty: none) to start
  /// at instead: it is run first (step0) and its sensitivities there, and the steps go on from
  /// it however its χ² compares with the base's; `at_model` names the model it was taken from.
  Eigen::VectorXd at;
  std::string at_model;
};

ModelGap recalibrate(const Evaluator& ev, const RecalibrationStart& start, const ModelGap& base,
                     const std::filesystem::path& folder, const DiagnosisControl& control);

}  // namespace stalk::diagnose
