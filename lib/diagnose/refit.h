// The refit of a blind-test truth by the absorbed base parameters (docs/theory.md §24.2): the
// least ‖d − g(x)‖₂ over x, d the truth's shift of the compared rows and g(x) the shift of
// the base model with the absorbed parameters at p_j e^{x_j} (each row in its replicate SD,
// |x_j| ≤ bound). Trust-region Gauss–Newton steps on a linear model of g, from the linear
// sensitivities J at the base, kept by Broyden's secant update after every run (Broyden 1965,
// Math. Comp. 19: 577–593, the "good" update), and replaced by sensitivities run at the best
// point where a step showed the model poor (linearise); in the recalibration's scaled
// coordinates u = x / bound (§23.5):
//   δ = argmin ‖(d − g(x_b)) − J δ‖ over ‖δ‖ ≤ Δ (trust_region_step, every singular value
//       above 10⁻⁹ of the largest), x = clip(x_b + δ, ±bound);
//   after the run, J ← J + (g(x) − g(x_b) − J Δx) Δxᵀ / (Δxᵀ Δx), Δx = x − x_b;
//   x becomes x_b where its ‖d − g‖ is less; with ρ the drop of ‖d − g‖² over the one J
//   predicted (0 where J predicted none) and s = ‖Δx‖ / bound the step taken (after the
//   clip), Δ doubles (at most 4) where ρ > 0.75 and s > 0.9 Δ, falls to s/2 where
//   ρ < 0.25, and to s/4 where the point fits no better; the model is poor where ρ < 0.25
//   or the point fits no better. A g with a value missing is not taken.
// x_b = 0, g = 0 and Δ = 2 at the start. The level is the least ‖d − g‖ of the points run.
#pragma once

#include <utility>

#include <Eigen/Dense>

namespace stalk::diagnose {

class Refit {
 public:
  Refit(Eigen::VectorXd d, Eigen::MatrixXd j, double bound);

  /// The next point to run, x (not u).
  Eigen::VectorXd proposal() const;

  /// The rows' shift g run at x: the secant update, the best point and the radius; true
  /// where x became the best point.
  bool take(const Eigen::VectorXd& x, const Eigen::VectorXd& g);

  /// The sensitivities run at the best point replace the secant model's.
  void linearise(Eigen::MatrixXd j) { j_ = std::move(j), poor_ = false; }
  /// The last step showed the linear model poor: sensitivities at the best point are due.
  bool poor() const { return poor_; }

  /// The least ‖d − g‖ of the points run (‖d‖ before any).
  double level() const { return (d_ - g_).norm(); }
  const Eigen::VectorXd& best() const { return x_; }
  Eigen::VectorXd residual() const { return d_ - g_; }    ///< d − g at the best point
  const Eigen::MatrixXd& jacobian() const { return j_; }  ///< per unit x
  double radius() const { return radius_; }

 private:
  Eigen::VectorXd d_;
  Eigen::MatrixXd j_;
  double bound_, radius_ = 2.0;
  bool poor_ = false;
  Eigen::VectorXd x_, g_;  ///< the best point and its shift
};

}  // namespace stalk::diagnose
