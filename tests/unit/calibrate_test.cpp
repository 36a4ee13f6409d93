// The parts of a calibration checked on their own: Lenth's pseudo standard error against a hand
// computation on Montgomery's Example 6.2 effects, the screening of a Plackett–Burman design
// whose active factors are known, and measured curves read, checked and resampled.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "calibrate/targets.h"
#include "doe/designs.h"
#include "doe/screening.h"
#include "support.h"

namespace stalk::test {
namespace {

TEST_CASE("Lenth's pseudo standard error of Montgomery's Example 6.2", "[calibrate]") {
  // The 15 effects of the unreplicated 2^4 filtration experiment (Montgomery, Design and
  // Analysis of Experiments, Example 6.2). By hand: the median |c| is 2.625, so s0 = 3.9375;
  // the ten |c| below 2.5 s0 = 9.84 have the median (1.625 + 1.875)/2 = 1.75, so
  // PSE = 1.5 × 1.75 = 2.625.
  const std::vector<double> effects = {21.625,  3.125,  9.875,  14.625, 0.125,
                                       -18.125, 16.625, 2.375,  -0.375, -1.125,
                                       1.875,   4.125,  -1.625, -2.625, 1.375};
  CHECK(doe::lenth_pse(effects) == Approx(2.625).epsilon(1e-14));
  CHECK_THROWS(doe::lenth_pse({0.0, 0.0}));
}

TEST_CASE("a Plackett-Burman screening finds the factors that act", "[calibrate]") {
  // y = 10 + 3 A − 2 C + 0.5 E + a fixed small disturbance, on PB-12 for 7 factors with two
  // centre points: A, C and E are significant, the others are not, and A leads the Pareto order.
  doe::Design d = doe::plackett_burman(7, 12);
  const Eigen::Index n = d.coded.rows();
  d.coded.conservativeResize(n + 2, Eigen::NoChange);
  d.coded.bottomRows(2).setZero();
  Eigen::VectorXd y(d.coded.rows());
  for (Eigen::Index r = 0; r < y.size(); ++r)
    y(r) = 10 + 3 * d.coded(r, 0) - 2 * d.coded(r, 2) + 0.5 * d.coded(r, 4) +
           0.05 * std::sin(1.7 * static_cast<double>(r));
  const doe::SurfaceFit fit =
      doe::fit_surface(d.coded, y, doe::model_terms(7, doe::ModelOrder::linear));
  const doe::Screening s = doe::screen(fit, 7, 0.05, doe::ScreenMethod::automatic);
  CHECK(s.method == doe::ScreenMethod::anova);  // 14 runs, 8 terms: 6 residual df
  CHECK(s.df == 6);
  CHECK(s.effects.front().factor == 0);
  CHECK(s.effects.front().effect == Approx(6.0).margin(0.1));  // 2 × 3
  for (const doe::Effect& e : s.effects)
    CHECK(e.is_significant == (e.factor == 0 || e.factor == 2 || e.factor == 4));
  // Saturated (no centre points): Lenth's method, m/3 degrees of freedom.
  const doe::Design pb = doe::plackett_burman(11, 12);
  Eigen::VectorXd z(12);
  for (Eigen::Index r = 0; r < 12; ++r)
    z(r) = 5 + 4 * pb.coded(r, 6) + 0.02 * std::cos(2.3 * static_cast<double>(r));
  const doe::SurfaceFit sat =
      doe::fit_surface(pb.coded, z, doe::model_terms(11, doe::ModelOrder::linear));
  const doe::Screening l = doe::screen(sat, 11, 0.05, doe::ScreenMethod::automatic);
  CHECK(l.method == doe::ScreenMethod::lenth);
  CHECK(l.df == Approx(11.0 / 3.0));
  CHECK(l.effects.front().factor == 6);
  CHECK(l.effects.front().is_significant);
  CHECK_FALSE(l.effects[1].is_significant);
  CHECK_THROWS(doe::screen(sat, 11, 0.05, doe::ScreenMethod::anova));
}

std::filesystem::path write_csv(const std::string& name, const std::string& text) {
  static const auto dir = fresh_folder("calibrate-csv");
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST_CASE("measured curves are read in their units, checked and resampled", "[calibrate]") {
  calibrate::CurveTarget c;
  // Two replicates in mm and N: F = 1 N/mm · δ and F = 1.1 N/mm · δ, the second longer.
  calibrate::read_replicate(write_csv("a.csv", "time,displacement,force\n0,0,0\n1,1,1\n2,2,2\n"),
                            1e-3, 1.0, {"test"}, c);
  calibrate::read_replicate(write_csv("b.csv", "displacement,force\n0,0\n1.5,1.65\n3,3.3\n"), 1e-3,
                            1.0, {"test"}, c);
  calibrate::resample(c, 4);
  REQUIRE(c.stations.size() == 4);
  CHECK(c.stations.back() == Approx(2e-3));  // the shorter replicate's end
  for (std::size_t s = 0; s < 4; ++s) {
    const double x_mm = 0.5 * static_cast<double>(s + 1);
    CHECK(c.mean[s] == Approx(1.05 * x_mm));
    CHECK(c.sd[s] == Approx(std::sqrt(2 * std::pow(0.05 * x_mm, 2))));  // sample SD, n − 1 = 1
  }
  CHECK(std::isnan(calibrate::interpolate({0, 1}, {0, 1}, 1.5)));
  CHECK(calibrate::interpolate({0, 1}, {0, 10}, 0.25) == Approx(2.5));
  calibrate::CurveTarget bad;
  CHECK_THROWS_WITH(calibrate::read_replicate(write_csv("c.csv", "displacement,force\n0,0\n1,x\n"),
                                              1e-3, 1, {"t"}, bad),
                    Catch::Contains("c.csv:3") && Catch::Contains("expected a number, found 'x'"));
  CHECK_THROWS_WITH(calibrate::read_replicate(write_csv("d.csv", "displacement,force\n1,0\n1,1\n"),
                                              1e-3, 1, {"t"}, bad),
                    Catch::Contains("d.csv:3") && Catch::Contains("must be sorted"));
  CHECK_THROWS_WITH(calibrate::read_replicate(write_csv("e.csv", "displacement,force\n0,0\n"), 1e-3,
                                              1, {"t"}, bad),
                    Catch::Contains("at least 2 rows"));
  CHECK_THROWS_WITH(calibrate::read_replicate("/nonexistent/f.csv", 1e-3, 1, {"t"}, bad),
                    Catch::Contains("cannot read"));
}

}  // namespace
}  // namespace stalk::test
