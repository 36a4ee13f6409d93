// Recalibration of a model against the calibration load cases' rows (docs/theory.md §23.5):
// Gauss–Newton on x = (ln p_j of the active absorbed parameters, s of the effect), from a start
// (the signatures' linear step). Each iteration runs the model at x and, unless it is the last,
// x with each active parameter at ln(1 + h_j) more and the effect at s_e more (less, as far as
// its range allows, at the
// top of its range); with r the standardised residual and A the standardised sensitivities
// there, the step is δ = A⁺ r (pseudo-inverse of rank by singular values above 1e-9 of the
// largest), s kept in its range and every |ln p_j| ≤ ln 3. A point that does not beat the best
// so far (or lost a row: a run without a value) is not stepped from: the next point lies half
// way back to the best; at the last iteration, which runs no sensitivities, that halfway point
// is run at once, up to twice (iteration<k>_retry<r>). The result is the best point run, or the
// base model itself (best_iteration −1) when none beat it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "diagnose/evaluate.h"

namespace stalk::diagnose {

struct RecalibrationStart {
  std::string label;
  int effect = -1;    ///< index in Diagnosis::effects, −1: none
  Eigen::VectorXd x;  ///< ln p of every absorbed parameter
  double strength = 0.0;
  std::vector<bool> active;  ///< per absorbed parameter: moves
  int parameters = 0;        ///< k of AICc and BIC: the rank ρ of the base sensitivities (+ 1)
};

ModelGap recalibrate(const Evaluator& ev, const RecalibrationStart& start, const ModelGap& base,
                     const std::filesystem::path& folder, const DiagnosisControl& control);

}  // namespace stalk::diagnose
