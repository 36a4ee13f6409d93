// Which unmodelled effect explains the gap (docs/theory.md §23.3), in the linear model of the
// standardised residual r_i = (ȳ_i − y_i)/SE_i over the N quantities of the calibration load
// cases (the caller passes r, J and S whitened, W r, W J, W S, when the rows carry joint
// resolution shifts: gap.h):
//   J  (N × P)  the base parameters' sensitivities, ∂y_i/∂ln p_j / SE_i (what recalibrating
//               them could absorb);  Q an orthonormal basis of its column space (SVD, rank ρ
//               by the singular values σ_k ≥ 1/ln 3: a direction whose whole permitted range,
//               |δ ln p| ≤ ln 3, moves the rows by less than one SE is not determined by the
//               data, and recalibration cannot absorb along it).
//   S_e (N)     effect e's signature, ∂y_i/∂s / SE_i.
//   r⊥ = r − Q Qᵀ r,  s⊥ = S_e − Q Qᵀ S_e        (what recalibration cannot absorb)
//   χ²₀ = |r|² (base model), χ²_r = |r⊥|² (recalibrated), ν = N − rank J
//   ŝ = s⊥ᵀ r⊥ / |s⊥|² clamped to the effect's range, SE(ŝ) = 1/|s⊥|
//   Δχ² = 2 ŝ s⊥ᵀ r⊥ − ŝ² |s⊥|²   (= (s⊥ᵀ r⊥)²/|s⊥|² unclamped: the χ² an added effect removes)
//   match = s⊥ᵀ r⊥ /(|s⊥| |r⊥|),  identifiability = |s⊥| / |S_e|
//   p = P(χ²₁ > Δχ²), Bonferroni over the K effects that apply: significant when K p < α.
//   confusion C_ab = |s⊥_aᵀ s⊥_b| /(|s⊥_a| |s⊥_b|).
// Verdicts: "undetermined" when ν ≤ 0 (the base parameters can meet every row, so nothing is
// tested); "consistent" when P(χ²_ν > χ²_r) ≥ α (recalibration alone closes the gap to the
// noise), else the best significant effect ("explained" when what it leaves is within the
// noise, P(χ²_{ν−1} > χ²_r − Δχ²) ≥ α, else "partly explained"), else "unexplained".
// The base-parameter step that goes with an effect at ŝ is δ ln p = J⁺ (r − S_e ŝ).
// With a curvature B_e (signatures run at several strengths, quadratic_signature), effect e's
// shift is S_e s + B_e s² and ŝ minimises f(s) = |r⊥ − s s⊥ − s² b⊥|² over its range
// (b⊥ = B_e − Q Qᵀ B_e): Δχ² = χ²_r − f(ŝ), match and identifiability of the secant
// v = S_e + ŝ B_e (v⊥ against r⊥, |v⊥|/|v|), SE(ŝ) = 1/|s⊥ + 2 ŝ b⊥|, the step
// J⁺ (r − S_e ŝ − B_e ŝ²); confusion stays of the tangents S_e. B_e = 0 is the linear case.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace stalk::diagnose {

/// Half the permitted range of a recalibrated parameter's ln p: |δ ln p| ≤ ln 3.
constexpr double kParameterHalfRange = 1.0986122886681098;

struct EffectScore {
  int effect = 0;  ///< column of the signatures
  bool applies = true;
  double strength = 0.0, strength_se = 0.0;
  double delta_chi2 = 0.0, p = 1.0, p_adjusted = 1.0;
  double match = 0.0, identifiability = 0.0;
  bool significant = false;
  bool at_bound = false;  ///< ŝ was clamped to the effect's range
};

struct Attribution {
  int n = 0, rank = 0;
  double chi2_base = 0.0, chi2_recalibrated = 0.0, p_recalibrated = 1.0;
  Eigen::VectorXd base_step;        ///< δ ln p of recalibration alone
  std::vector<EffectScore> scores;  ///< per effect, in the signatures' order
  std::vector<int> ranking;         ///< effects that apply, by Δχ², largest first
  Eigen::MatrixXd confusion;        ///< effects × effects
  std::string verdict;              ///< consistent, explained, partly explained, unexplained
  int best = -1;                    ///< the effect named (explained or partly), else −1

  /// δ ln p with effect e at strength s.
  Eigen::VectorXd step_with(int e, double s) const;
  /// Effect e's shift of the rows at strength s, S_e s + B_e s² (same frame as `residual`).
  Eigen::VectorXd shift(int e, double s) const;
  Eigen::MatrixXd j_pinv, jacobian, signatures;
  Eigen::MatrixXd curvature;  ///< B, as `signatures` (empty: every effect linear)
  Eigen::VectorXd residual;
  Eigen::VectorXd singular_values;  ///< of J ln 3 (ρ of them ≥ 1)
};

struct EffectRange {
  double lowest = 0.0, highest = 0.0;
  bool applies = true;
};

/// How many of the singular values `sv` (largest first) are kept: those above 1e-9 of the
/// largest and ≥ `floor` (the rank rule of the attribution and the trust-region step).
int kept_singular_values(const Eigen::VectorXd& sv, double floor);

/// The pseudo-inverse of `a` by SVD on its kept singular values; their count in `rank` (and
/// U's columns of them in `basis`, all singular values in `singular`, when given).
Eigen::MatrixXd pseudo_inverse(const Eigen::MatrixXd& a, int& rank,
                               Eigen::MatrixXd* basis = nullptr, double floor = 0.0,
                               Eigen::VectorXd* singular = nullptr);

/// What of a shift d (rows, each in its SE) recalibration cannot take up: d less its
/// least-squares fit by the columns of J (the absorbed parameters' sensitivities, same units),
/// on the column basis of pseudo_inverse with the singular-value `floor` (0: every direction
/// above 10⁻⁹ of the largest), so a rank-deficient J is allowed. With floor 0, its norm is a
/// blind-test truth's level (theory §24.2); with 1/ln 3, per row, the resolution SD (§23.2).
Eigen::VectorXd unabsorbed(const Eigen::VectorXd& d, const Eigen::MatrixXd& j, double floor = 0.0);

/// The quadratic through the origin of an effect's shifts run at strengths s_k (k = 1..K, each
/// > 0 and distinct), given as secant slopes g_k = Δ_k / s_k (rows × K): the S and B of
/// Δ(s) = S s + B s² that minimise Σ_k |Δ_k − S s_k − B s_k²|², i.e. g_k regressed on s_k with
/// weights s_k². One strength gives S = g_1 and B = 0; two pass through both.
void quadratic_signature(const std::vector<double>& strengths, const Eigen::MatrixXd& slopes,
                         Eigen::VectorXd& tangent, Eigen::VectorXd& curvature);

/// Effect e's secant S_e + s B_e (S_e where `curvature` has no column e): its shift at s, over
/// s. The linear column a recalibration starts from, which agrees with the curve at 0 and s.
Eigen::VectorXd secant(const Eigen::MatrixXd& tangent, const Eigen::MatrixXd& curvature, int e,
                       double s);

/// The s in [lowest, highest] that minimises |u − s a − s² b|²: of 0 (clamped into the range),
/// the ends and the real roots of its derivative between them, the lowest, the first in that
/// order on a tie.
double curve_minimum(const Eigen::VectorXd& u, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                     double lowest, double highest);

/// `curvature` (rows × effects, empty: none) makes each effect's shift S_e s + B_e s².
Attribution attribute(const Eigen::VectorXd& residual, const Eigen::MatrixXd& base,
                      const Eigen::MatrixXd& signatures, const std::vector<EffectRange>& ranges,
                      double alpha, const Eigen::MatrixXd& curvature = Eigen::MatrixXd());

}  // namespace stalk::diagnose
