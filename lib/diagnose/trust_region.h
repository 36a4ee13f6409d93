// The trust-region step of a linearised least-squares problem (docs/theory.md §23.5), in the
// recalibration's scaled coordinates u (u = 1 is half a variable's permitted range: ln 3 of a
// parameter's ln p, (s_max − s_min)/2 of an effect's strength):
//   minimise |r − A δ|²  subject to |δ| ≤ Δ,
// solved through the singular values σ_k ≥ max(σ_floor, 1e-9 σ_1) of A = U Σ Vᵀ, b = Uᵀ r:
//   δ(μ) = Σ_k σ_k b_k /(σ_k² + μ) v_k,   μ = 0 when |δ(0)| ≤ Δ, else the μ > 0 with |δ(μ)| = Δ
// (Levenberg 1944, Marquardt 1963; Moré, "The Levenberg–Marquardt algorithm: implementation
// and theory", 1978, §2: δ(μ) is the minimiser on the ball |δ| ≤ |δ(μ)|, |δ(μ)| falls as μ
// grows). σ_floor = 1 drops the directions whose whole half range moves the rows by less than
// one standard error: the data cannot determine them inside their range (their estimate's
// standard error 1/σ_k exceeds it).
#pragma once

#include <Eigen/Dense>

namespace stalk::diagnose {

struct TrustStep {
  Eigen::VectorXd delta;        ///< the step δ, one entry per column of A
  double predicted_chi2 = 0.0;  ///< |r − A δ|²
  double mu = 0.0;              ///< the damping that meets the radius (0: the step is inside)
  int rank = 0;                 ///< singular values kept
};

/// The step of least |r − A δ| within |δ| ≤ radius, on the singular values ≥ floor.
TrustStep trust_region_step(const Eigen::MatrixXd& a, const Eigen::VectorXd& r, double radius,
                            double floor);

}  // namespace stalk::diagnose
