// The recalibration's trust-region step (lib/diagnose/trust_region.h) against what defines it:
// inside the radius it is the least-squares solution; on the radius it has length Δ, meets
// (AᵀA + μI)δ = Aᵀr with μ > 0 and no point of the ball fits better; as Δ → 0 it turns to the
// gradient Aᵀr; a direction below the singular-value floor takes no step. And the attribution's
// rank: a base parameter whose whole permitted range moves the rows by less than one SE is not
// absorbed, so a near-zero column gives the attribution of an exactly zero one.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "diagnose/attribution.h"
#include "diagnose/trust_region.h"
#include "support.h"

namespace stalk::test {
namespace {

using namespace stalk::diagnose;

struct Linear {
  Eigen::MatrixXd a;
  Eigen::VectorXd r;
  explicit Linear(int n = 10, int p = 3, unsigned seed = 3) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g;
    a.resize(n, p), r.resize(n);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < p; ++k)
        a(i, k) = 4 * g(rng);
      r(i) = 10 * g(rng);
    }
  }
};

TEST_CASE("the trust-region step inside and on its radius", "[diagnose]") {
  const Linear m;
  const Eigen::VectorXd ls = m.a.colPivHouseholderQr().solve(m.r);
  SECTION("a radius the least-squares step fits in gives that step") {
    const TrustStep t = trust_region_step(m.a, m.r, 2 * ls.norm(), 1.0);
    CHECK(t.mu == 0.0);
    CHECK(t.rank == 3);
    CHECK((t.delta - ls).norm() < 1e-12 * ls.norm());
    STALK_CHECK_REL(t.predicted_chi2, (m.r - m.a * ls).squaredNorm(), 1e-12);
  }
  SECTION("a smaller radius gives the best point on it") {
    const double radius = 0.3 * ls.norm();
    const TrustStep t = trust_region_step(m.a, m.r, radius, 1.0);
    STALK_CHECK_REL(t.delta.norm(), radius, 1e-12);
    REQUIRE(t.mu > 0);
    const Eigen::VectorXd kkt =
        (m.a.transpose() * m.a + t.mu * Eigen::MatrixXd::Identity(3, 3)) * t.delta -
        m.a.transpose() * m.r;
    CHECK(kkt.norm() < 1e-9 * (m.a.transpose() * m.r).norm());
    // No point of the ball, on it or inside, fits better.
    std::mt19937 rng(11);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 2000; ++k) {
      Eigen::Vector3d v(g(rng), g(rng), g(rng));
      v *= radius * std::cbrt(u(rng)) / v.norm();
      CHECK((m.r - m.a * v).squaredNorm() >= t.predicted_chi2);
    }
  }
  SECTION("a vanishing radius steps along the gradient") {
    const TrustStep t = trust_region_step(m.a, m.r, 1e-8, 1.0);
    const Eigen::VectorXd grad = m.a.transpose() * m.r;
    CHECK(t.delta.normalized().dot(grad.normalized()) > 1 - 1e-9);
  }
}

TEST_CASE("a direction below the singular-value floor takes no step", "[diagnose]") {
  Linear m;
  m.a.col(2) *= 1e-3;  // its singular value ≈ 0.04: the rows move 0.04 SE over u = 1
  const TrustStep floored = trust_region_step(m.a, m.r, 1e9, 1.0);
  CHECK(floored.rank == 2);
  // It is the least-squares step of the two other columns (the third is nearly orthogonal to
  // their span's complement, so the comparison holds to its 1e-3).
  const Eigen::VectorXd two = m.a.leftCols(2).colPivHouseholderQr().solve(m.r);
  CHECK(std::abs(floored.delta(2)) < 1.0);
  const TrustStep unfloored = trust_region_step(m.a, m.r, 1e9, 0.0);
  CHECK(unfloored.rank == 3);
  CHECK(std::abs(unfloored.delta(2)) > 100.0);
  CHECK((floored.delta.head(2) - two).norm() < 0.05 * two.norm());
  // Nothing to fit, or nothing to fit with: no step.
  CHECK(trust_region_step(m.a, Eigen::VectorXd::Zero(10), 1.0, 1.0).delta.norm() == 0.0);
  CHECK(trust_region_step(Eigen::MatrixXd::Zero(10, 3), m.r, 1.0, 1.0).delta.norm() == 0.0);
}

TEST_CASE("a parameter the rows barely feel is not absorbed by the attribution", "[diagnose]") {
  const Linear m(12, 3, 5);
  Eigen::MatrixXd s(12, 2);
  std::mt19937 rng(9);
  std::normal_distribution<double> g;
  for (int i = 0; i < 12; ++i)
    s(i, 0) = 3 * g(rng), s(i, 1) = 3 * g(rng);
  const std::vector<EffectRange> ranges(2, EffectRange{-10, 10, true});
  Eigen::MatrixXd zero = m.a, faint = m.a;
  zero.col(2).setZero();
  // Over |δ ln p| ≤ ln 3 the third parameter moves the rows by 0.01 SE at most.
  faint.col(2) *= 0.01 / (kParameterHalfRange * m.a.col(2).norm());
  const Eigen::VectorXd r = m.r + 2.0 * s.col(1);
  const Attribution a0 = attribute(r, zero, s, ranges, 0.05);
  const Attribution a1 = attribute(r, faint, s, ranges, 0.05);
  CHECK(a0.rank == 2);
  CHECK(a1.rank == 2);
  REQUIRE(a1.singular_values.size() == 3);
  CHECK(a1.singular_values(2) < 0.02);
  STALK_CHECK_REL(a1.chi2_recalibrated, a0.chi2_recalibrated, 1e-3);
  CHECK(a1.verdict == a0.verdict);
  CHECK(a1.ranking == a0.ranking);
  for (int e = 0; e < 2; ++e)
    STALK_CHECK_REL(a1.scores[e].delta_chi2, a0.scores[e].delta_chi2, 1e-3);
}

}  // namespace
}  // namespace stalk::test
