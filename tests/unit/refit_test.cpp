// The refit of a truth by the absorbed parameters (diagnose/refit.h, docs/theory.md §24.2):
// trust-region steps on Broyden's secant model from the linear sensitivities, against shifts
// known in closed form.
#include <catch2/catch.hpp>

#include <limits>

#include "diagnose/attribution.h"
#include "diagnose/refit.h"

namespace stalk::test {
namespace {

using diagnose::Refit;

/// Runs `steps` points of the refit of d against g, as the blind test does.
template <class G>
Refit refit(const Eigen::VectorXd& d, const Eigen::MatrixXd& j, double bound, int steps, G g) {
  Refit r(d, j, bound);
  for (int m = 0; m < steps; ++m) {
    const Eigen::VectorXd x = r.proposal();
    if (x == r.best()) break;
    r.take(x, g(x));
  }
  return r;
}

TEST_CASE("a linear shift: one step leaves the linear level", "[blind]") {
  Eigen::MatrixXd j(4, 2);
  j << 1, 0, 0, 2, 1, 1, 0, 0;
  const Eigen::Vector2d x_true(0.3, -0.2);
  Eigen::VectorXd d = j * x_true;
  d(3) = 0.7;  // a row no parameter moves
  const auto g = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return j * x; };
  Refit r(d, j, 1.0);
  CHECK(r.level() == Approx(d.norm()));
  const Eigen::VectorXd x = r.proposal();
  r.take(x, g(x));
  CHECK(r.level() == Approx(diagnose::unabsorbed(d, j).norm()).epsilon(1e-12));
  CHECK(r.level() == Approx(0.7).epsilon(1e-12));
  CHECK((r.best() - x_true).norm() < 1e-12);
  // Nothing left to run: the next proposal is the best point.
  CHECK((r.proposal() - r.best()).norm() < 1e-12);
}

TEST_CASE("a curved shift: the refit takes up what the linear level leaves", "[blind]") {
  // g(x) = (x₁ + 0.5 x₁², x₂ + 0.4 x₁ x₂, 0.6 x₁², 0): the third row moves only through the
  // curvature, so the linear level counts it, and the refit finds x* where g(x*) = d there.
  const auto g = [](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Eigen::VectorXd y(4);
    y << x(0) + 0.5 * x(0) * x(0), x(1) + 0.4 * x(0) * x(1), 0.6 * x(0) * x(0), 0.0;
    return y;
  };
  Eigen::MatrixXd j(4, 2);  // the sensitivities at 0
  j << 1, 0, 0, 1, 0, 0, 0, 0;
  const Eigen::Vector2d x_true(0.6, -0.4);
  Eigen::VectorXd d = g(x_true);
  d(3) = 0.5;
  const double linear = diagnose::unabsorbed(d, j).norm();
  REQUIRE(linear > 0.54);  // √(0.216² + 0.5²)
  const Refit r = refit(d, j, 1.0, 12, g);
  CHECK(r.level() < 0.5 + 1e-3);
  CHECK(r.level() >= 0.5 - 1e-12);  // the fourth row is out of reach
  CHECK((r.best() - x_true).norm() < 1e-2);
}

TEST_CASE("the refit stays within the bound", "[blind]") {
  const auto g = [](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Eigen::VectorXd y(2);
    y << x(0), x(0) * x(0);
    return y;
  };
  Eigen::MatrixXd j(2, 1);
  j << 1, 0;
  Eigen::VectorXd d(2);
  d << 3.0, 9.0;  // g(3): beyond a bound of 1
  Refit r(d, j, 1.0);
  for (int m = 0; m < 6; ++m) {
    const Eigen::VectorXd x = r.proposal();
    CHECK(x.cwiseAbs().maxCoeff() <= 1.0);
    if (x == r.best()) break;
    r.take(x, g(x));
  }
  CHECK(r.best()(0) == 1.0);
  CHECK(r.level() == Approx(std::hypot(2.0, 8.0)));
}

TEST_CASE("a point that fits worse is learnt from but not stepped from", "[blind]") {
  Eigen::MatrixXd j(2, 1);
  j << 1, 0;
  Eigen::VectorXd d(2);
  d << 1.0, 0.0;
  Refit r(d, j, 1.0);
  Eigen::VectorXd x(1), g(2);
  x << 0.5;
  g << -0.5, 0.0;  // the parameter moves the row the other way
  r.take(x, g);
  CHECK(r.best()(0) == 0.0);
  CHECK(r.level() == Approx(1.0));
  CHECK(r.jacobian()(0, 0) == Approx(-1.0));  // Broyden: Δg / Δx
  CHECK(r.radius() == Approx(0.125));         // a quarter of the step
  CHECK(r.proposal()(0) == Approx(-0.125));   // the right way, within the radius
}

TEST_CASE("nearly collinear sensitivities: the radius holds the steps", "[blind]") {
  // Two parameters that move the rows almost alike, and a curvature along their difference:
  // J⁺ d asks for a difference of about 200 that the rows punish; the refit must still
  // approach the point that fits, d = g(x*), without taking a worse one.
  const auto g = [](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Eigen::VectorXd y(3);
    const double u = x(0) - x(1);
    y << x(0) + x(1), x(0) + 1.001 * x(1) + 2.0 * u * u, 3.0 * u * u;
    return y;
  };
  Eigen::MatrixXd j(3, 2);
  j << 1, 1, 1, 1.001, 0, 0;
  const Eigen::Vector2d x_true(0.3, 0.1);
  const Eigen::VectorXd d = g(x_true);
  Refit r(d, j, 1.0986);
  int steps = 0;
  for (; steps < 30; ++steps) {
    const Eigen::VectorXd x = r.proposal();
    if (x == r.best()) break;
    CHECK((x - r.best()).norm() <= 1.0986 * r.radius() * (1 + 1e-9) + 1e-15);  // within the radius
    r.take(x, g(x));
  }
  CHECK(r.level() < 0.02 * d.norm());
  CHECK(steps > 1);  // the curvature costs steps: the first, J⁺ d, does not fit
}

TEST_CASE("the radius follows the gain, and a poor model asks for sensitivities", "[blind]") {
  // Four parameters that each move one row: the first step is the radius' (‖δ‖ = 2, each
  // entry at the bound 1) and gains what J promised, so Δ doubles.
  const Eigen::MatrixXd j = Eigen::MatrixXd::Identity(4, 4);
  const Eigen::VectorXd d = Eigen::VectorXd::Constant(4, 3.0);
  Refit r(d, j, 1.0);
  REQUIRE(r.radius() == 2.0);
  Eigen::VectorXd x = r.proposal();
  REQUIRE((x - Eigen::VectorXd::Ones(4)).norm() < 1e-9);
  CHECK(r.take(x, j * x));
  CHECK(r.radius() == Approx(4.0));
  CHECK_FALSE(r.poor());
  // A step of 0.5 that gains a ninth of the promise: taken, Δ falls to half the step, and
  // the model is poor.
  x(0) += 0.5;
  Eigen::VectorXd g = Eigen::VectorXd::Ones(4);
  g(0) = 1.05;  // ‖d − g‖² 16 → 15.8025, where J promised 14.25
  CHECK(r.take(x, g));
  CHECK(r.radius() == Approx(0.25));
  CHECK(r.poor());
  CHECK(r.best()(0) == Approx(1.5));
  r.linearise(2.0 * Eigen::MatrixXd::Identity(4, 4));
  CHECK_FALSE(r.poor());
  CHECK(r.jacobian()(0, 0) == 2.0);
  // A run that leaves a value missing teaches nothing.
  g(1) = std::numeric_limits<double>::quiet_NaN();
  x(1) += 0.1;
  CHECK_FALSE(r.take(x, g));
  CHECK(r.jacobian() == 2.0 * Eigen::MatrixXd::Identity(4, 4));
  CHECK(r.best()(1) == Approx(1.0));
  CHECK(r.radius() == Approx(0.25));
}

TEST_CASE("a refit with no parameters or no rows keeps its start", "[blind]") {
  Eigen::VectorXd d(2);
  d << 3.0, 4.0;
  const Refit none(d, Eigen::MatrixXd(2, 0), 1.0);
  CHECK(none.proposal().size() == 0);
  CHECK(none.level() == 5.0);
  const Refit empty(Eigen::VectorXd(0), Eigen::MatrixXd(0, 2), 1.0);
  CHECK(empty.proposal() == Eigen::VectorXd::Zero(2));
  CHECK(empty.level() == 0.0);
}

}  // namespace
}  // namespace stalk::test
