#include "diagnose/attribution.h"

#include <algorithm>
#include <cmath>

#include "diagnose/gap.h"

namespace stalk::diagnose {

Eigen::VectorXd Attribution::step_with(int e, double s) const {
  if (j_pinv.size() == 0) return Eigen::VectorXd();
  return j_pinv * (residual - signatures.col(e) * s);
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
                      double alpha) {
  Attribution a;
  a.n = static_cast<int>(r.size());
  a.residual = r, a.jacobian = base, a.signatures = sig;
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
    if (s.applies) {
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
