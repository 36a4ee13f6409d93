// The refit of a truth by the absorbed base parameters (refit.h, docs/theory.md §24.2).
#include "diagnose/refit.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "diagnose/trust_region.h"

namespace stalk::diagnose {
namespace {

constexpr double kMaxRadius = 4.0;

}  // namespace

Refit::Refit(Eigen::VectorXd d, Eigen::MatrixXd j, double bound)
    : d_(std::move(d)),
      j_(std::move(j)),
      bound_(bound),
      x_(Eigen::VectorXd::Zero(j_.cols())),
      g_(Eigen::VectorXd::Zero(d_.size())) {}

Eigen::VectorXd Refit::proposal() const {
  if (j_.cols() == 0 || d_.size() == 0) return x_;
  const Eigen::VectorXd du = trust_region_step(j_ * bound_, d_ - g_, radius_, 0.0).delta;
  return (x_ + bound_ * du).cwiseMax(-bound_).cwiseMin(bound_);
}

bool Refit::take(const Eigen::VectorXd& x, const Eigen::VectorXd& g) {
  if (!g.allFinite() || g.size() != d_.size()) return false;  // no fit: nothing to learn
  const Eigen::VectorXd dx = x - x_;
  const double dx2 = dx.squaredNorm();
  if (dx2 == 0) return false;
  const Eigen::VectorXd r = d_ - g_;
  const double now = r.squaredNorm(), predicted = now - (r - j_ * dx).squaredNorm(),
               run = (d_ - g).squaredNorm(), step = std::sqrt(dx2) / bound_;
  j_ += (g - g_ - j_ * dx) * dx.transpose() / dx2;
  if (!(run < now)) {
    radius_ = 0.25 * step, poor_ = true;
    return false;
  }
  const double rho = predicted > 0 ? (now - run) / predicted : 0.0;
  poor_ = rho < 0.25;
  if (rho > 0.75 && step > 0.9 * radius_)
    radius_ = std::min(2.0 * radius_, kMaxRadius);
  else if (rho < 0.25)
    radius_ = 0.5 * step;
  x_ = x, g_ = g;
  return true;
}

}  // namespace stalk::diagnose
