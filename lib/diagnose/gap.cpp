#include "diagnose/gap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace stalk::diagnose {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// P(t_ν > |z|), the normal tail for ν = ∞.
double upper_tail(double z, double dof) {
  if (std::isinf(dof))
    return boost::math::cdf(boost::math::complement(boost::math::normal(), std::abs(z)));
  return boost::math::cdf(boost::math::complement(boost::math::students_t(dof), std::abs(z)));
}

/// Welch–Satterthwaite: the degrees of freedom of a + b + known, a and b each with its own,
/// `known` a variance without uncertainty.
double welch_dof(double a, double dof_a, double b, double dof_b, double known) {
  const double den =
      (std::isinf(dof_a) ? 0.0 : a * a / dof_a) + (std::isinf(dof_b) ? 0.0 : b * b / dof_b);
  const double sum = a + b + known;
  return den > 0 ? sum * sum / den : kInf;
}

}  // namespace

double normal_score(double z, double dof) {
  if (!std::isfinite(z)) return kNaN;
  if (std::isinf(dof) || !(dof > 0)) return std::abs(z);
  const double tail = std::max(upper_tail(z, dof), std::numeric_limits<double>::denorm_min());
  return boost::math::quantile(boost::math::complement(boost::math::normal(), tail));
}

namespace {

/// A row's replicate variances s²/n and s_y²/n_y with their degrees of freedom (∞: known).
struct Variances {
  double measured, measured_dof, simulated, simulated_dof;
};

Variances variances(const GapRow& r) {
  return {std::isfinite(r.measured_sd) && r.n > 0 ? r.measured_sd * r.measured_sd / r.n : kNaN,
          r.sd_assumed || r.n <= 1 ? kInf : r.n - 1.0,
          std::isfinite(r.simulated_sd) && r.n_simulated > 1
              ? r.simulated_sd * r.simulated_sd / r.n_simulated
              : 0.0,
          r.n_simulated > 1 ? r.n_simulated - 1.0 : kInf};
}

/// SE⁰, the SE without s_d (the replicates' alone), of a row whose shift is joint (else 0).
double joint_se(const GapRow& r) {
  if (!r.resolution_joint || r.resolution_shift == 0.0) return 0.0;
  const Variances v = variances(r);
  return std::sqrt(v.measured + v.simulated);
}

}  // namespace

void score_rows(std::vector<GapRow>& rows) {
  for (GapRow& r : rows) {
    r.relative_error = r.measured != 0 ? (r.simulated - r.measured) / std::abs(r.measured) : kNaN;
    const Variances v = variances(r);
    const double var_d = r.resolution_shift * r.resolution_shift;
    r.se = std::sqrt(v.measured + v.simulated + var_d);
    r.dof = welch_dof(v.measured, v.measured_dof, v.simulated, v.simulated_dof, var_d);
    if (std::isfinite(r.se) && r.se > 0 && std::isfinite(r.simulated)) {
      r.z = (r.simulated - r.measured) / r.se;
      r.p = 2 * upper_tail(r.z, r.dof);
    } else {
      r.z = r.p = kNaN;
    }
  }
}

Eigen::MatrixXd whitening(const std::vector<GapRow>& rows, const std::vector<int>& which) {
  const auto n = static_cast<Eigen::Index>(which.size());
  Eigen::VectorXd h = Eigen::VectorXd::Zero(n), scale = Eigen::VectorXd::Ones(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const GapRow& r = rows[static_cast<std::size_t>(which[static_cast<std::size_t>(i)])];
    if (const double se0 = joint_se(r); se0 > 0)
      scale(i) = r.se / se0, h(i) = r.resolution_shift / se0;
  }
  const double hh = h.squaredNorm();
  Eigen::MatrixXd w = Eigen::MatrixXd::Identity(n, n);
  // c/|h|² = (1 − 1/√(1 + |h|²))/|h|², written without the cancellation at small |h|.
  const double root = std::sqrt(1.0 + hh);
  if (hh > 0) w -= 1.0 / (root * (1.0 + root)) * h * h.transpose();
  return w * scale.asDiagonal();
}

void control_rows(std::vector<GapRow>& rows, Control control, double alpha) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (std::isfinite(rows[k].p))
      order.push_back(k);
    else
      rows[k].controlled = kNaN, rows[k].flagged = false;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return rows[a].p < rows[b].p; });
  const double m = static_cast<double>(order.size());
  if (control == Control::benjamini_hochberg) {
    double running = 1.0;
    for (std::size_t i = order.size(); i-- > 0;) {
      running = std::min(running, m * rows[order[i]].p / static_cast<double>(i + 1));
      rows[order[i]].controlled = running;
    }
  } else {
    double running = 0.0;
    for (std::size_t i = 0; i < order.size(); ++i) {
      running = std::max(running, std::min(1.0, (m - static_cast<double>(i)) * rows[order[i]].p));
      rows[order[i]].controlled = running;
    }
  }
  for (const std::size_t k : order)
    rows[k].flagged = rows[k].controlled < alpha;
}

std::vector<int> scored_rows(const std::vector<GapRow>& rows, bool held_out) {
  std::vector<int> which;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (rows[k].held_out == held_out && std::isfinite(rows[k].z))
      which.push_back(static_cast<int>(k));
  return which;
}

namespace {

/// W z over the rows `which`.
Eigen::VectorXd whitened_z(const std::vector<GapRow>& rows, const std::vector<int>& which) {
  Eigen::VectorXd z(static_cast<Eigen::Index>(which.size()));
  for (std::size_t i = 0; i < which.size(); ++i)
    z(static_cast<Eigen::Index>(i)) = rows[static_cast<std::size_t>(which[i])].z;
  return whitening(rows, which) * z;
}

}  // namespace

double chi_square(const std::vector<GapRow>& rows, bool held_out, int& n) {
  const std::vector<int> which = scored_rows(rows, held_out);
  n = static_cast<int>(which.size());
  return whitened_z(rows, which).squaredNorm();
}

double chi_square_t(const std::vector<GapRow>& rows, bool held_out) {
  const std::vector<int> which = scored_rows(rows, held_out);
  // Whitened first, then each component scored for its row's ν without s_d.
  const Eigen::VectorXd w = whitened_z(rows, which);
  double sum = 0;
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    const GapRow& r = rows[static_cast<std::size_t>(which[static_cast<std::size_t>(i)])];
    double dof = r.dof;
    if (joint_se(r) > 0) {
      const Variances v = variances(r);
      dof = welch_dof(v.measured, v.measured_dof, v.simulated, v.simulated_dof, 0);
    }
    const double q = normal_score(w(i), dof);
    sum += q * q;
  }
  return sum;
}

double chi_square_tail(double x, double dof) {
  if (!(dof > 0)) return kNaN;
  if (!(x > 0)) return 1.0;
  return boost::math::cdf(boost::math::complement(boost::math::chi_squared(dof), x));
}

double aicc(double chi2, int k, int n) {
  if (n <= k + 1) return kNaN;
  return chi2 + 2.0 * k + 2.0 * k * (k + 1) / static_cast<double>(n - k - 1);
}

double bic(double chi2, int k, int n) {
  return chi2 + k * std::log(static_cast<double>(n));
}

double closure(double before, double after, int n) {
  if (!(before > n)) return kNaN;
  return (before - after) / (before - n);
}

}  // namespace stalk::diagnose
