// The attribution with curved signatures (theory §23.3): the quadratic through an effect's runs
// at several strengths, the minimum of a quartic along it, and the scores of an effect whose
// shift bends, each against a closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "diagnose/attribution.h"

namespace stalk::test {
namespace {

using namespace stalk::diagnose;

/// Rows × columns of unit normal draws.
Eigen::MatrixXd draws(int rows, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int k = 0; k < cols; ++k)
      m(i, k) = g(rng);
  return m;
}

TEST_CASE("the quadratic through an effect's runs at several strengths", "[diagnose]") {
  const Eigen::MatrixXd tb = draws(6, 2, 3);
  const Eigen::VectorXd t = tb.col(0), b = tb.col(1);
  // Secant slopes g(s) = Δ(s)/s of Δ(s) = t s + b s².
  const auto slopes = [&](const std::vector<double>& s, const Eigen::VectorXd& noise) {
    Eigen::MatrixXd g(6, static_cast<Eigen::Index>(s.size()));
    for (std::size_t k = 0; k < s.size(); ++k)
      g.col(static_cast<Eigen::Index>(k)) = t + s[k] * b + noise * (k == 1 ? 1.0 : 0.0) / s[k];
    return g;
  };
  Eigen::VectorXd tangent, curvature;
  SECTION("one strength is the linear signature") {
    quadratic_signature({0.5}, slopes({0.5}, Eigen::VectorXd::Zero(6)), tangent, curvature);
    CHECK((tangent - (t + 0.5 * b)).norm() < 1e-14);
    CHECK(curvature.norm() == 0.0);
  }
  SECTION("an exact quadratic is recovered from two and from three strengths") {
    for (const std::vector<double>& s : {std::vector<double>{0.5, 1.0}, {0.5, 1.0, 2.0}}) {
      quadratic_signature(s, slopes(s, Eigen::VectorXd::Zero(6)), tangent, curvature);
      CHECK((tangent - t).norm() < 1e-12);
      CHECK((curvature - b).norm() < 1e-12);
    }
  }
  SECTION("with three strengths, the fit is the least-squares one") {
    // A shift e added to the middle run's Δ only: the normal equations in closed form.
    const Eigen::VectorXd e = draws(6, 1, 5).col(0);
    const std::vector<double> s{0.5, 1.0, 2.0};
    quadratic_signature(s, slopes(s, e), tangent, curvature);
    // Residuals Δ_k − t' s_k − b' s_k² are orthogonal to (s_k) and (s_k²), row by row.
    for (int i = 0; i < 6; ++i) {
      double r_s = 0, r_s2 = 0;
      for (std::size_t k = 0; k < s.size(); ++k) {
        const double delta = t(i) * s[k] + b(i) * s[k] * s[k] + (k == 1 ? e(i) : 0.0);
        const double left = delta - tangent(i) * s[k] - curvature(i) * s[k] * s[k];
        r_s += left * s[k], r_s2 += left * s[k] * s[k];
      }
      CHECK(std::abs(r_s) < 1e-12);
      CHECK(std::abs(r_s2) < 1e-12);
    }
    CHECK((curvature - b).norm() > 1e-3);  // the fit moved: not a curve through every run
  }
  SECTION("repeated strengths are refused") {
    CHECK_THROWS_AS(
        quadratic_signature({1.0, 1.0}, Eigen::MatrixXd::Zero(6, 2), tangent, curvature),
        std::invalid_argument);
  }
}

TEST_CASE("the minimum of a quartic along a curved shift", "[diagnose]") {
  const Eigen::MatrixXd ab = draws(8, 2, 11);
  const Eigen::VectorXd a = ab.col(0), b = ab.col(1);
  const auto f = [&](const Eigen::VectorXd& u, double s) {
    return (u - s * a - s * s * b).squaredNorm();
  };
  SECTION("a point on the curve is found exactly") {
    for (const double s0 : {-1.7, 0.4, 2.5}) {
      const Eigen::VectorXd u = s0 * a + s0 * s0 * b;
      CHECK(curve_minimum(u, a, b, -3, 3) == Approx(s0).epsilon(1e-10));
    }
  }
  SECTION("off the curve, no point of a fine grid is lower") {
    const Eigen::VectorXd u = 1.3 * a + 1.69 * b + 0.8 * draws(8, 1, 13).col(0);
    const double s = curve_minimum(u, a, b, -2, 4);
    for (int k = 0; k <= 6000; ++k)
      CHECK(f(u, s) <= f(u, -2 + 1e-3 * k) + 1e-12);
  }
  SECTION("the range clamps it, and b = 0 is the linear estimate") {
    // The curve meets u at 2.5, outside [0, 1]: the minimum over [0, 1] is in it, and no
    // point of a fine grid of [0, 1] is lower.
    const Eigen::VectorXd u = 2.5 * a + 6.25 * b;
    const double s = curve_minimum(u, a, b, 0, 1);
    CHECK(s >= 0.0);
    CHECK(s <= 1.0);
    CHECK(f(u, s) > 1e-6);
    for (int k = 0; k <= 2000; ++k)
      CHECK(f(u, s) <= f(u, 5e-4 * k) + 1e-12);
    const Eigen::VectorXd lin = 0.7 * a;
    CHECK(curve_minimum(lin, a, Eigen::VectorXd::Zero(8), -5, 5) == Approx(0.7).epsilon(1e-12));
    CHECK(curve_minimum(lin, a, Eigen::VectorXd::Zero(8), 0, 0.5) == 0.5);
  }
  SECTION("of two local minima the lower is kept") {
    // f(s) = (4 − s²)² + (0.5 − 0.3 s)²: minima near s = 2 (f ≈ 0.01) and s = −2 (f ≈ 1.2).
    Eigen::VectorXd e1 = Eigen::VectorXd::Zero(8), e2 = e1;
    e1(0) = 1, e2(3) = 1;
    const Eigen::VectorXd u = 4 * e1 + 0.5 * e2, slope = 0.3 * e2;
    const double s = curve_minimum(u, slope, e1, -3, 3);
    CHECK(s > 1.9);
    CHECK(s < 2.1);
    CHECK((u - s * slope - s * s * e1).squaredNorm() < 0.011);
    // Mirrored, the other one.
    CHECK(curve_minimum(u, -slope, e1, -3, 3) == Approx(-s).epsilon(1e-12));
  }
}

TEST_CASE("an effect whose shift bends is scored along its curve", "[diagnose]") {
  const Eigen::MatrixXd m = draws(14, 6, 17);
  const Eigen::MatrixXd j = 3 * m.leftCols(2);
  const Eigen::MatrixXd sig = 2 * m.middleCols(2, 2), curv = m.rightCols(2);
  Eigen::VectorXd offset(2);
  offset << 0.2, -0.1;
  const std::vector<EffectRange> ranges{{-1, 5, true}, {-1, 5, true}};
  const double s0 = 1.5;
  const Eigen::VectorXd r = j * offset + sig.col(0) * s0 + curv.col(0) * (s0 * s0);
  SECTION("the strength, Δχ² and step come from the curve") {
    const Attribution a = attribute(r, j, sig, ranges, 0.05, curv);
    CHECK(a.scores[0].strength == Approx(s0).epsilon(1e-9));
    // The curve meets r⊥ exactly: all of χ²_r is removed.
    CHECK(a.scores[0].delta_chi2 == Approx(a.chi2_recalibrated).epsilon(1e-9));
    CHECK(a.scores[0].match == Approx(1.0).epsilon(1e-9));
    CHECK(a.ranking.front() == 0);
    const Eigen::VectorXd step = a.step_with(0, a.scores[0].strength);
    CHECK((step - offset).norm() < 1e-9);
    CHECK_FALSE(a.scores[0].at_bound);
  }
  SECTION("the linear attribution of the same residual does worse") {
    const Attribution lin = attribute(r, j, sig, ranges, 0.05);
    const Attribution cur = attribute(r, j, sig, ranges, 0.05, curv);
    CHECK(lin.scores[0].delta_chi2 < cur.scores[0].delta_chi2);
  }
  SECTION("a zero curvature gives the linear attribution bit for bit") {
    const Attribution lin = attribute(r, j, sig, ranges, 0.05);
    const Attribution zero = attribute(r, j, sig, ranges, 0.05, Eigen::MatrixXd::Zero(14, 2));
    for (int e = 0; e < 2; ++e) {
      CHECK(zero.scores[e].strength == lin.scores[e].strength);
      CHECK(zero.scores[e].delta_chi2 == lin.scores[e].delta_chi2);
      CHECK(zero.scores[e].match == lin.scores[e].match);
      CHECK(zero.scores[e].strength_se == lin.scores[e].strength_se);
    }
  }
  SECTION("a curve that would go on falling past the range stops at its bound") {
    std::vector<EffectRange> narrow = ranges;
    narrow[0] = {0, 1, true};
    const Attribution a = attribute(r, j, sig, narrow, 0.05, curv);
    CHECK(a.scores[0].strength == 1.0);
    CHECK(a.scores[0].at_bound);
    CHECK(a.scores[0].delta_chi2 > 0);
    CHECK(a.scores[0].delta_chi2 < a.chi2_recalibrated);
  }
  SECTION("a curvature of the wrong shape is refused") {
    CHECK_THROWS_AS(attribute(r, j, sig, ranges, 0.05, Eigen::MatrixXd::Zero(3, 2)),
                    std::invalid_argument);
  }
}

}  // namespace
}  // namespace stalk::test
