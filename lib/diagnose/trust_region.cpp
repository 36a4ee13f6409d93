#include "diagnose/trust_region.h"

#include <cmath>

#include "diagnose/attribution.h"

namespace stalk::diagnose {

TrustStep trust_region_step(const Eigen::MatrixXd& a, const Eigen::VectorXd& r, double radius,
                            double floor) {
  TrustStep t;
  t.delta = Eigen::VectorXd::Zero(a.cols());
  t.predicted_chi2 = r.squaredNorm();
  if (a.size() == 0 || r.size() == 0 || !(radius > 0)) return t;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  t.rank = kept_singular_values(sv, floor);
  if (t.rank == 0) return t;
  const Eigen::VectorXd sigma = sv.head(t.rank);
  const Eigen::VectorXd b = svd.matrixU().leftCols(t.rank).transpose() * r;
  // The step's coefficients on v_k at damping μ.
  const auto coefficients = [&](double mu) -> Eigen::VectorXd {
    return (sigma.array() * b.array() / (sigma.array().square() + mu)).matrix();
  };
  Eigen::VectorXd c = coefficients(0.0);
  if (c.norm() > radius) {
    // |δ(μ)| ≤ |Σ σ_k b_k v_k| / μ = |Aᵀ r| / μ brackets the root above; |δ(μ)| falls
    // monotonically, so bisection finds it to the last bits.
    double lo = 0.0, hi = (sigma.array() * b.array()).matrix().norm() / radius;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (coefficients(mid).norm() > radius ? lo : hi) = mid;
    }
    t.mu = hi;
    c = coefficients(hi);
  }
  t.delta = svd.matrixV().leftCols(t.rank) * c;
  t.predicted_chi2 = (r - a * t.delta).squaredNorm();
  return t;
}

}  // namespace stalk::diagnose
