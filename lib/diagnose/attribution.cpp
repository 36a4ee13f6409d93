#include "diagnose/attribution.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "diagnose/gap.h"

namespace stalk::diagnose {

Eigen::VectorXd secant(const Eigen::MatrixXd& tangent, const Eigen::MatrixXd& curvature, int e,
                       double s) {
  Eigen::VectorXd v = tangent.col(e);
  if (curvature.cols() > e) v += s * curvature.col(e);
  return v;
}

Eigen::VectorXd Attribution::shift(int e, double s) const {
  return secant(signatures, curvature, e, s) * s;
}

Eigen::VectorXd Attribution::step_with(int e, double s) const {
  if (j_pinv.size() == 0) return Eigen::VectorXd();
  return j_pinv * (residual - shift(e, s));
}

void quadratic_signature(const std::vector<double>& strengths, const Eigen::MatrixXd& slopes,
                         Eigen::VectorXd& tangent, Eigen::VectorXd& curvature) {
  const auto k = static_cast<Eigen::Index>(strengths.size());
  if (k == 0 || slopes.cols() != k)
    throw std::invalid_argument("quadratic_signature: one slope column per strength");
  if (k == 1) {
    tangent = slopes.col(0), curvature = Eigen::VectorXd::Zero(slopes.rows());
    return;
  }
  // Weighted regression of g on s, weights w = s²: [Σw Σws; Σws Σws²] [S; B] = [Σw g; Σws g].
  double w0 = 0, w1 = 0, w2 = 0;
  Eigen::VectorXd g0 = Eigen::VectorXd::Zero(slopes.rows()), g1 = g0;
  for (Eigen::Index j = 0; j < k; ++j) {
    const double sj = strengths[static_cast<std::size_t>(j)], w = sj * sj;
    w0 += w, w1 += w * sj, w2 += w * sj * sj;
    g0 += w * slopes.col(j), g1 += w * sj * slopes.col(j);
  }
  const double det = w0 * w2 - w1 * w1;
  if (!(std::abs(det) > 1e-12 * w0 * w2))
    throw std::invalid_argument("quadratic_signature: the strengths must be distinct");
  tangent = (w2 * g0 - w1 * g1) / det;
  curvature = (w0 * g1 - w1 * g0) / det;
}

double curve_minimum(const Eigen::VectorXd& u, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                     double lowest, double highest) {
  const auto f = [&](double s) { return (u - s * a - s * s * b).squaredNorm(); };
  std::vector<double> candidates{lowest, highest};
  // f′/2 = c3 s³ + c2 s² + c1 s + c0; its real roots from the companion matrix, polished by
  // Newton's method on the cubic (or the one root of the linear case, b = 0).
  const double c3 = 2 * b.squaredNorm(), c2 = 3 * a.dot(b), c1 = a.squaredNorm() - 2 * u.dot(b),
               c0 = -u.dot(a);
  if (c3 > 1e-24 * std::max(1.0, a.squaredNorm())) {
    Eigen::Matrix3d companion;
    companion << -c2 / c3, -c1 / c3, -c0 / c3, 1, 0, 0, 0, 1, 0;
    const Eigen::EigenSolver<Eigen::Matrix3d> eig(companion, false);
    for (int k = 0; k < 3; ++k) {
      const std::complex<double> z = eig.eigenvalues()(k);
      if (std::abs(z.imag()) > 1e-7 * (1 + std::abs(z.real()))) continue;
      double s = z.real();
      for (int it = 0; it < 3; ++it) {
        const double g = ((c3 * s + c2) * s + c1) * s + c0, dg = (3 * c3 * s + 2 * c2) * s + c1;
        if (dg == 0) break;
        s -= g / dg;
      }
      candidates.push_back(s);
    }
  } else if (c1 != 0) {
    candidates.push_back(-c0 / c1);
  }
  double best = std::clamp(0.0, lowest, highest), best_f = f(best);
  for (const double s : candidates)
    if (s >= lowest && s <= highest && std::isfinite(s))
      if (const double v = f(s); v < best_f) best = s, best_f = v;
  return best;
}

int kept_singular_values(const Eigen::VectorXd& sv, double floor) {
  const double tol = 1e-9 * (sv.size() > 0 ? sv(0) : 0.0);
  int rank = 0;
  while (rank < sv.size() && sv(rank) > tol && sv(rank) >= floor)
    ++rank;
  return rank;
}

Eigen::MatrixXd pseudo_inverse(const Eigen::MatrixXd& a, int& rank, Eigen::MatrixXd* basis,
                               double floor, Eigen::VectorXd* singular) {
  rank = 0;
  if (a.size() == 0) return Eigen::MatrixXd::Zero(a.cols(), a.rows());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  rank = kept_singular_values(sv, floor);
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(sv.size());
  for (int k = 0; k < rank; ++k)
    inv(k) = 1.0 / sv(k);
  if (basis != nullptr) *basis = svd.matrixU().leftCols(rank);
  if (singular != nullptr) *singular = sv;
  return svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
}

Eigen::VectorXd unabsorbed(const Eigen::VectorXd& d, const Eigen::MatrixXd& j, double floor) {
  int rank = 0;
  Eigen::MatrixXd q;
  (void)pseudo_inverse(j, rank, &q, floor);
  return rank > 0 ? Eigen::VectorXd(d - q * (q.transpose() * d)) : d;
}

Attribution attribute(const Eigen::VectorXd& r, const Eigen::MatrixXd& base,
                      const Eigen::MatrixXd& sig, const std::vector<EffectRange>& ranges,
                      double alpha, const Eigen::MatrixXd& curvature) {
  if (curvature.size() > 0 && (curvature.rows() != r.size() || curvature.cols() != sig.cols()))
    throw std::invalid_argument("attribute: the curvature is not the signatures' shape");
  Attribution a;
  a.n = static_cast<int>(r.size());
  a.residual = r, a.jacobian = base, a.signatures = sig, a.curvature = curvature;
  const int n_effects = static_cast<int>(sig.cols());
  // The column space of the base sensitivities and the pseudo-inverse, by SVD.
  Eigen::MatrixXd q(a.n, 0);
  if (base.cols() > 0) {
    a.j_pinv = pseudo_inverse(base, a.rank, &q, 1.0 / kParameterHalfRange, &a.singular_values);
    a.singular_values *= kParameterHalfRange;
    a.base_step = a.j_pinv * r;
  }
  const auto perp = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return q.cols() > 0 ? Eigen::VectorXd(v - q * (q.transpose() * v)) : v;
  };
  const Eigen::VectorXd rp = perp(r);
  a.chi2_base = r.squaredNorm(), a.chi2_recalibrated = rp.squaredNorm();
  const double dof = a.n - a.rank;
  a.p_recalibrated = dof > 0 ? chi_square_tail(a.chi2_recalibrated, dof) : std::nan("");

  std::vector<Eigen::VectorXd> sp(static_cast<std::size_t>(n_effects));
  int n_apply = 0;
  for (int e = 0; e < n_effects; ++e) {
    EffectScore s;
    s.effect = e;
    const EffectRange& range = ranges[static_cast<std::size_t>(e)];
    const Eigen::VectorXd col = sig.col(e);
    sp[static_cast<std::size_t>(e)] = perp(col);
    const double norm = sp[static_cast<std::size_t>(e)].norm();
    s.applies = range.applies && col.allFinite() && norm > 1e-9 * std::max(1.0, col.norm());
    const bool curved = s.applies && curvature.cols() > e && curvature.col(e).allFinite() &&
                        curvature.col(e).squaredNorm() > 0;
    if (curved) {
      ++n_apply;
      const Eigen::VectorXd& a_p = sp[static_cast<std::size_t>(e)];
      const Eigen::VectorXd b_p = perp(curvature.col(e));
      const double est = curve_minimum(rp, a_p, b_p, range.lowest, range.highest);
      const Eigen::VectorXd left = rp - est * a_p - est * est * b_p;
      const Eigen::VectorXd tangent = a_p + 2 * est * b_p, secant = a_p + est * b_p;
      // At a bound when f still falls beyond it: f′ = −2 leftᵀ(s⊥ + 2 s b⊥).
      const double slope = -2 * left.dot(tangent);
      s.at_bound = (est == range.highest && slope < 0) || (est == range.lowest && slope > 0);
      s.strength = est;
      s.strength_se =
          tangent.norm() > 0 ? 1.0 / tangent.norm() : std::numeric_limits<double>::infinity();
      s.delta_chi2 = std::max(0.0, rp.squaredNorm() - left.squaredNorm());
      s.match =
          rp.norm() > 0 && secant.norm() > 0 ? secant.dot(rp) / (secant.norm() * rp.norm()) : 0.0;
      const double whole = (col + est * curvature.col(e)).norm();
      s.identifiability = whole > 0 ? secant.norm() / whole : 0.0;
      s.p = chi_square_tail(s.delta_chi2, 1.0);
    } else if (s.applies) {
      ++n_apply;
      const double proj = sp[static_cast<std::size_t>(e)].dot(rp);
      double est = proj / (norm * norm);
      const double clamped = std::clamp(est, range.lowest, range.highest);
      s.at_bound = clamped != est;
      est = clamped;
      s.strength = est, s.strength_se = 1.0 / norm;
      s.delta_chi2 = std::max(0.0, 2 * est * proj - est * est * norm * norm);
      s.match = rp.norm() > 0 ? proj / (norm * rp.norm()) : 0.0;
      s.identifiability = col.norm() > 0 ? norm / col.norm() : 0.0;
      s.p = chi_square_tail(s.delta_chi2, 1.0);
    }
    a.scores.push_back(s);
  }
  for (EffectScore& s : a.scores)
    if (s.applies) {
      s.p_adjusted = std::min(1.0, s.p * n_apply);
      s.significant = s.p_adjusted < alpha;
      a.ranking.push_back(s.effect);
    }
  if (dof <= 0)  // no degree of freedom left: no effect can be tested
    for (EffectScore& s : a.scores)
      s.significant = false;
  std::sort(a.ranking.begin(), a.ranking.end(), [&](int x, int y) {
    return a.scores[static_cast<std::size_t>(x)].delta_chi2 >
           a.scores[static_cast<std::size_t>(y)].delta_chi2;
  });
  a.confusion = Eigen::MatrixXd::Zero(n_effects, n_effects);
  for (int x = 0; x < n_effects; ++x)
    for (int y = 0; y < n_effects; ++y) {
      const auto& u = sp[static_cast<std::size_t>(x)];
      const auto& v = sp[static_cast<std::size_t>(y)];
      const double d = u.norm() * v.norm();
      a.confusion(x, y) = d > 0 ? std::abs(u.dot(v)) / d : 0.0;
    }

  if (dof <= 0) {
    a.verdict = "undetermined";  // the base parameters can meet every row: nothing is tested
  } else if (a.p_recalibrated >= alpha) {
    a.verdict = "consistent";
  } else if (!a.ranking.empty() &&
             a.scores[static_cast<std::size_t>(a.ranking.front())].significant) {
    a.best = a.ranking.front();
    const double left = a.chi2_recalibrated - a.scores[static_cast<std::size_t>(a.best)].delta_chi2;
    a.verdict =
        dof - 1 > 0 && chi_square_tail(left, dof - 1) < alpha ? "partly explained" : "explained";
  } else {
    a.verdict = "unexplained";
  }
  return a;
}

}  // namespace stalk::diagnose
