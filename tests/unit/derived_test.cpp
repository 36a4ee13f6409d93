// Derived results of a load test against closed forms of synthetic curves.
#include <cmath>
#include <functional>
#include <numbers>

#include "loadcase/derived.h"
#include "specimen/section_properties.h"
#include "support.h"

using namespace stalk;
using loadcase::Curve;
using loadcase::FitSource;

namespace {

// A curve through (displacement, force); the other columns are zero.
Curve make_curve(std::vector<double> x, std::vector<double> f) {
  Curve c;
  const std::size_t n = x.size();
  c.time.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    c.time[k] = 0.01 * k;
  c.displacement = std::move(x);
  c.force = std::move(f);
  c.fx.assign(n, 0.0);
  c.fy.assign(n, 0.0);
  c.fz = c.force;
  c.broken.assign(n, 0);
  c.kinetic.assign(n, 0.0);
  c.bond_strain.assign(n, 0.0);
  c.external_work.assign(n, 0.0);
  return c;
}

// Rows k = 0 … n_rows − 1 at δ = k h, F = force(k).
Curve sampled(std::size_t n_rows, double h, const std::function<double(std::size_t)>& force) {
  std::vector<double> x(n_rows), f(n_rows);
  for (std::size_t k = 0; k < n_rows; ++k) {
    x[k] = k * h;
    f[k] = force(k);
  }
  return make_curve(std::move(x), std::move(f));
}

// A straight line F = f0 + k δ up to row `peak`, then the forces `after`, one row each.
Curve line_then(double f0, double k, double h, std::size_t peak, std::vector<double> after) {
  return sampled(peak + 1 + after.size(), h,
                 [&](std::size_t i) { return i <= peak ? f0 + k * (i * h) : after[i - peak - 1]; });
}

}  // namespace

TEST_CASE("a straight line then a drop: peak, stiffness, work and the drop", "[derived]") {
  const double f0 = 0.2, k = 2e4, h = 1e-5;
  auto c = line_then(f0, k, h, 100, {6.0, 5.0});
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.kinetic[i] = 0.5 * i;
    c.external_work[i] = -static_cast<double>(i);  // the ratio uses |W|
    c.broken[i] = i > 100 ? 30 : static_cast<std::int64_t>(i / 20);
  }
  const auto d = loadcase::derive(c);
  const double fp = f0 + k * 100 * h, xp = 100 * h;
  CHECK(d.n_rows == 103);
  CHECK(d.peak_row == 100);
  STALK_CHECK_REL(d.peak_force, fp, 1e-15);
  STALK_CHECK_REL(d.peak_displacement, xp, 1e-15);
  // Window [0.1, 0.5]·F_peak: f0 + k i h in [2.02, 10.1] for i = 10 … 49.
  const auto& s = d.initial_stiffness;
  CHECK(s.source == FitSource::window);
  CHECK(s.n_points == 40);
  CHECK(s.window_low == 0.1);
  CHECK(s.window_high == 0.5);
  STALK_CHECK_REL(s.slope, k, 1e-12);
  STALK_CHECK_REL(s.intercept, f0, 1e-12);
  STALK_CHECK_REL(s.r_squared, 1.0, 1e-12);
  // The trapezoid rule is exact on straight segments.
  const double w_peak = 0.5 * (f0 + fp) * xp;
  STALK_CHECK_REL(d.work_to_peak, w_peak, 1e-12);
  STALK_CHECK_REL(d.total_work, w_peak + 0.5 * (fp + 6.0) * h + 0.5 * (6.0 + 5.0) * h, 1e-12);
  CHECK(d.final_force == 5.0);
  STALK_CHECK_REL(d.final_displacement, 102 * h, 1e-15);
  CHECK(d.kinetic_ratio_at_peak == 0.5);
  CHECK(d.kinetic_ratio_at_end == 0.5);
  CHECK(d.drop_rows == std::vector<std::size_t>{101});
  CHECK(d.n_load_drops() == 1);
  CHECK(d.broken_at_peak == 5);
  CHECK(d.broken_at_end == 30);
}

TEST_CASE("a bilinear curve: the stiffness is the first branch's, the work the trapezoids'",
          "[derived]") {
  const double k1 = 1e4, k2 = 2e3, h = 1e-5, f0 = 0.05;
  const double fy = f0 + k1 * 60 * h;
  const auto c = sampled(121, h, [&](std::size_t i) {
    return i <= 60 ? f0 + k1 * (i * h) : fy + k2 * ((i - 60.0) * h);
  });
  const auto d = loadcase::derive(c);
  const double fp = fy + k2 * 60 * h;
  CHECK(d.peak_row == 120);
  STALK_CHECK_REL(d.peak_force, fp, 1e-14);
  // Window [0.725, 3.625] N: 0.05 + 0.1 i for i = 7 … 35.
  CHECK(d.initial_stiffness.source == FitSource::window);
  CHECK(d.initial_stiffness.n_points == 29);
  STALK_CHECK_REL(d.initial_stiffness.slope, k1, 1e-12);
  STALK_CHECK_REL(d.initial_stiffness.intercept, f0, 1e-10);
  const double w = 0.5 * (f0 + fy) * 60 * h + 0.5 * (fy + fp) * 60 * h;
  STALK_CHECK_REL(d.work_to_peak, w, 1e-12);
  STALK_CHECK_REL(d.total_work, w, 1e-12);
  CHECK(d.n_load_drops() == 0);
}

TEST_CASE("the rising part ends where the force first exceeds the window", "[derived]") {
  // Slope k to 6.05 N, a fall to 3 N, then a softer rise (k2) to the peak 10.07 N: the
  // softened branch passes through the window too, but is not part of the initial loading.
  const double k = 1e4, k2 = 7e3, h = 1e-5;
  const auto c = sampled(163, h, [&](std::size_t i) {
    return i <= 60 ? 0.05 + k * (i * h) : 3.0 + k2 * ((i - 61.0) * h);
  });
  const auto d = loadcase::derive(c);
  CHECK(d.peak_row == 162);
  STALK_CHECK_REL(d.peak_force, 3.0 + k2 * (101 * h), 1e-14);
  // Window [1.007, 5.035] N: rows 10 … 49 of the first branch (row 50 is above it).
  CHECK(d.initial_stiffness.n_points == 40);
  STALK_CHECK_REL(d.initial_stiffness.slope, k, 1e-12);
  CHECK(d.n_load_drops() == 1);
  CHECK(d.drop_rows[0] == 61);
}

TEST_CASE("a parabola: peak, work and the least-squares slope in closed form", "[derived]") {
  // F = a δ (D − δ) on N + 1 rows: peak a D²/4 at D/2.
  const std::size_t n = 1000;
  const double half = n / 2.0;  // D/2 in rows
  const double big_d = 2e-3, h = big_d / n, a = 400.0 / (big_d * big_d);
  const auto c = sampled(n + 1, h, [&](std::size_t i) { return a * (i * h) * (big_d - i * h); });
  const auto d = loadcase::derive(c);
  CHECK(d.peak_row == n / 2);
  STALK_CHECK_REL(d.peak_force, 100.0, 1e-14);
  // Euler–Maclaurin ends at the h² term for a quadratic: T = ∫F + h²/12 (F'(end) − F'(0)).
  STALK_CHECK_REL(d.work_to_peak, a * std::pow(big_d, 3) / 12 - h * h * a * big_d / 12, 1e-12);
  STALK_CHECK_REL(d.total_work, a * std::pow(big_d, 3) / 6 - h * h * a * big_d / 6, 1e-12);

  // The window [0.1, 0.5]·F_peak: δ from D/2 (1 − √0.9) to D/2 (1 − √0.5).
  const auto i_lo = static_cast<std::size_t>(std::ceil(half * (1 - std::sqrt(0.9))));
  const auto i_hi = static_cast<std::size_t>(std::floor(half * (1 - std::sqrt(0.5))));
  const auto& s = d.initial_stiffness;
  CHECK(s.source == FitSource::window);
  REQUIRE(s.n_points == static_cast<int>(i_hi - i_lo + 1));
  // On evenly spaced points symmetric about their mean x̄, cov(x, x²) = 2 x̄ var(x): the line's
  // slope is F'(x̄) = a (D − 2 x̄), and the residual is the centred square, uncorrelated with x.
  const double x_mean = h * (i_lo + i_hi) / 2.0;
  const double slope = a * (big_d - 2 * x_mean);
  STALK_CHECK_REL(s.slope, slope, 1e-10);
  const double m = s.n_points;
  // The line passes through (x̄, ȳ), ȳ = a D x̄ − a (x̄² + var), var = h² (m² − 1)/12.
  STALK_CHECK_REL(s.intercept, a * (x_mean * x_mean - h * h * (m * m - 1) / 12), 1e-9);
  const double sum_j2 = m * (m * m - 1) / 12, sum_j4 = m * (m * m - 1) * (3 * m * m - 7) / 240;
  const double ss_fit = slope * slope * h * h * sum_j2;
  const double ss_res = a * a * std::pow(h, 4) * (sum_j4 - sum_j2 * sum_j2 / m);
  STALK_CHECK_REL(s.r_squared, ss_fit / (ss_fit + ss_res), 1e-9);
  // The smooth decline falls below 90 % of the peak at δ = D/2 (1 + √0.1): one drop.
  const auto i_drop = static_cast<std::size_t>(std::ceil(half * (1 + std::sqrt(0.1))));
  CHECK(d.drop_rows == std::vector<std::size_t>{i_drop});
}

TEST_CASE("a known noise pattern leaves the line and sets R² in closed form", "[derived]") {
  // F = k δ + ε p(i mod 3), p = (1, −2, 1): over whole periods Σ p = Σ i p = 0, so the fitted
  // line is the noise-free one and the residual sum of squares is 6 ε² per period.
  const double k = 1e4, h = 1e-5, eps = 1e-3;
  const double p[3] = {1.0, -2.0, 1.0};
  const auto c = line_then(0.0, k, h, 100, {2.0});
  auto noisy = c;
  for (std::size_t i = 0; i <= 100; ++i)
    noisy.force[i] += eps * p[i % 3];
  loadcase::DeriveOptions o;
  o.window_low = 0.295;  // rows 30 … 59: ten whole periods
  o.window_high = 0.595;
  const auto d = loadcase::derive(noisy, o);
  CHECK(d.peak_row == 100);
  STALK_CHECK_REL(d.peak_force, k * 100 * h - 2 * eps, 1e-14);
  const auto& s = d.initial_stiffness;
  REQUIRE(s.n_points == 30);
  STALK_CHECK_REL(s.slope, k, 1e-12);
  CHECK(std::abs(s.intercept) < 1e-12);
  const double mm = 30, sxx = h * h * mm * (mm * mm - 1) / 12;
  STALK_CHECK_REL(s.r_squared, k * k * sxx / (k * k * sxx + 10 * 6 * eps * eps), 1e-12);
  CHECK(d.n_load_drops() == 1);
  // Without noise the same window gives R² = 1.
  STALK_CHECK_REL(loadcase::derive(c, o).initial_stiffness.r_squared, 1.0, 1e-14);
}

TEST_CASE("too few rows in the window: the line through all rows to the peak", "[derived]") {
  // Forces 0.03, 0.13, …, 0.43 N: only 0.13 N lies in [0.043, 0.215] N.
  const double k = 1e3, h = 1e-4;
  const auto c = line_then(0.03, k, h, 4, {});
  const auto s = loadcase::derive(c).initial_stiffness;
  CHECK(s.source == FitSource::from_start);
  CHECK(s.n_points == 5);
  STALK_CHECK_REL(s.slope, k, 1e-12);
  STALK_CHECK_REL(s.intercept, 0.03, 1e-12);
  STALK_CHECK_REL(s.r_squared, 1.0, 1e-12);

  // Rows all at one displacement: no line.
  const auto flat = loadcase::derive(make_curve({1e-3, 1e-3, 1e-3}, {1.0, 2.0, 3.0}));
  CHECK(flat.initial_stiffness.source == FitSource::none);
  CHECK(flat.initial_stiffness.slope == 0.0);
  CHECK(flat.initial_stiffness.n_points == 0);
}

TEST_CASE("load drops on a saw-tooth, with hysteresis on a noisy decline", "[derived]") {
  // Four teeth 50 → 100 → 50 N; a 4 N dip on the second rise stays below 10 % of the peak.
  std::vector<double> f = {0, 25, 50, 75, 100};
  std::vector<std::size_t> drops;
  for (int tooth = 0; tooth < 4; ++tooth) {
    f.push_back(50);
    drops.push_back(f.size() - 1);
    for (const double v : {60.0, 70.0, 80.0, 90.0, 100.0}) {
      f.push_back(v);
      if (tooth == 1 && v == 70.0) f.push_back(66.0);
    }
  }
  std::vector<double> x(f.size());
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = 1e-4 * k;
  auto d = loadcase::derive(make_curve(x, f));
  CHECK(d.drop_rows == drops);
  CHECK(d.n_load_drops() == 4);

  // A decline with 1 N wiggles counts once; a re-rise by more than 10 N re-arms the detector.
  f = {0, 50, 100, 88, 89, 80, 81, 72, 73, 60, 75, 60};
  x.resize(f.size());
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = 1e-4 * k;
  d = loadcase::derive(make_curve(x, f));
  CHECK(d.drop_rows == std::vector<std::size_t>{3, 11});

  // The threshold is a fraction of the running peak: an early 15 % fall counts.
  f = {0, 5, 10, 8.5, 50, 100};
  x.resize(f.size());
  d = loadcase::derive(make_curve(x, f));
  CHECK(d.drop_rows == std::vector<std::size_t>{3});
  loadcase::DeriveOptions o;
  o.drop_fraction = 0.2;
  CHECK(loadcase::derive(make_curve(x, f), o).n_load_drops() == 0);
}

TEST_CASE("three-point bending: Eq. (1)-(3) on a hand-computed example", "[derived]") {
  // d1 = 10 mm, ω = 1.5 mm, L1 = 60 mm, k = 5000 N/m, F_peak = 12 N, μ = 0.2. Reference values
  // computed by hand in 40-digit decimal arithmetic:
  //   I = π (10⁴ − 7⁴) mm⁴ / 64 = 3.730150402285756e-10 m⁴
  //   E = k L1³ / (48 I) = 6.031928360371872e7 Pa,  G = E / 2.4 = 2.513303483488280e7 Pa
  //   EI = k L1³ / 48 = 0.0225 N m²,  σ = F L1 (d1/2) / (4 I) = 2.412771344148749e6 Pa
  const double k = 5000, h = 1e-5;
  const auto d = loadcase::derive(line_then(0.0, k, h, 240, {3.0}));
  REQUIRE(d.peak_force == Approx(12.0));
  const loadcase::BendSetup setup{.span = 60e-3, .outer_diameter = 10e-3, .wall = 1.5e-3};
  const auto r = loadcase::bend_results(d, setup);
  STALK_CHECK_REL(r.stiffness, k, 1e-13);
  STALK_CHECK_REL(r.second_moment, 3.730150402285756e-10, 1e-12);
  STALK_CHECK_REL(r.youngs_modulus, 6.031928360371872e7, 1e-12);
  STALK_CHECK_REL(r.shear_modulus, 2.513303483488280e7, 1e-12);
  STALK_CHECK_REL(r.flexural_rigidity, 0.0225, 1e-12);
  STALK_CHECK_REL(r.strength, 2.412771344148749e6 * d.peak_force / 12.0, 1e-12);
  // Eq. (2) as the paper writes it, E = F L1³ / (48 S I), at one point of the line.
  const double f = 6.0, s = f / k;
  STALK_CHECK_REL(r.youngs_modulus, f * std::pow(60e-3, 3) / (48 * s * r.second_moment), 1e-12);
  // The solid section ω = d1/2: I = π d1⁴ / 64, E = 4.583662361046586e7 Pa.
  const auto solid = loadcase::bend_results(
      d, {.span = 60e-3, .outer_diameter = 10e-3, .wall = 5e-3, .poisson_ratio = 0.3});
  STALK_CHECK_REL(solid.second_moment, std::numbers::pi * 1e-8 / 64, 1e-12);
  STALK_CHECK_REL(solid.youngs_modulus, 4.583662361046586e7, 1e-12);
  STALK_CHECK_REL(solid.shear_modulus, solid.youngs_modulus / 2.6, 1e-14);
  STALK_CHECK_REL(solid.flexural_rigidity, r.flexural_rigidity, 1e-15);

  auto bad = setup;
  bad.wall = 5.1e-3;
  CHECK_THROWS_WITH(loadcase::bend_results(d, bad), Catch::Contains("wall thickness"));
  bad = setup;
  bad.poisson_ratio = 0.6;
  CHECK_THROWS_WITH(loadcase::bend_results(d, bad), Catch::Contains("Poisson ratio"));
  bad = setup;
  bad.span = 0;
  CHECK_THROWS_WITH(loadcase::bend_results(d, bad), Catch::Contains("bending span"));
}

TEST_CASE("tension and compression: strength, modulus and strain at the peak", "[derived]") {
  // A = π (10² − 7²) mm² / 4 = 4.005530633326986e-5 m²; F_peak = 12 N, k = 5000 N/m, L0 = 50 mm:
  // strength 2.995857752318030e5 Pa, modulus 6.241370317329229e6 Pa, strain 2.4 mm / 50 mm.
  const auto d = loadcase::derive(line_then(0.0, 5000, 1e-5, 240, {3.0}));
  const double area = specimen::hollow_circle_area(10e-3, 1.5e-3);
  STALK_CHECK_REL(area, 4.005530633326986e-5, 1e-12);
  const auto r = loadcase::axial_results(d, {.gauge_length = 50e-3, .area = area});
  STALK_CHECK_REL(r.strength, 2.995857752318030e5 * d.peak_force / 12.0, 1e-12);
  STALK_CHECK_REL(r.modulus, 6.241370317329229e6, 1e-12);
  STALK_CHECK_REL(r.strain_at_peak, 2.4e-3 / 50e-3, 1e-12);
  CHECK_THROWS_WITH(loadcase::axial_results(d, {.gauge_length = 50e-3, .area = -1}),
                    Catch::Contains("cross-section area"));
}

TEST_CASE("shear: radial strain and the strength over the sheared planes", "[derived]") {
  const double b = 8e-3, area = std::numbers::pi * b * b / 4;
  const auto c = line_then(0.2, 1e5, 2e-5, 110, {50.0});
  const auto d = loadcase::derive(c);
  const double fp = 0.2 + 1e5 * 110 * 2e-5;
  const auto two = loadcase::shear_results(d, {.stem_diameter = b, .area = area, .n_planes = 2});
  STALK_CHECK_REL(two.strength, fp / (2 * area), 1e-14);
  STALK_CHECK_REL(two.strain_at_peak, 110 * 2e-5 / b, 1e-14);
  const auto one = loadcase::shear_results(d, {.stem_diameter = b, .area = area});
  STALK_CHECK_REL(one.strength, 2 * two.strength, 1e-15);
  const auto e = loadcase::radial_strain(c, b);
  REQUIRE(e.size() == c.size());
  STALK_CHECK_REL(e[50], 50 * 2e-5 / b, 1e-15);
  CHECK_THROWS_WITH(loadcase::shear_results(d, {.stem_diameter = b, .area = area, .n_planes = 3}),
                    Catch::Contains("sheared planes must be 1 or 2, got 3"));
  CHECK_THROWS_WITH(loadcase::radial_strain(c, 0.0), Catch::Contains("stem diameter"));
}

TEST_CASE("empty, one-row and malformed curves", "[derived]") {
  CHECK_THROWS_AS(loadcase::derive(Curve{}), std::invalid_argument);
  CHECK_THROWS_WITH(loadcase::derive(Curve{}), "the curve has no rows");

  const auto one = loadcase::derive(make_curve({0.0}, {0.2}));
  CHECK(one.peak_row == 0);
  CHECK(one.peak_force == 0.2);
  CHECK(one.work_to_peak == 0.0);
  CHECK(one.total_work == 0.0);
  CHECK(one.initial_stiffness.source == FitSource::none);
  CHECK(one.n_load_drops() == 0);
  CHECK(one.kinetic_ratio_at_end == 0.0);  // no external work yet

  auto c = make_curve({0.0, 1e-4}, {0.2, 1.0});
  c.kinetic.pop_back();
  CHECK_THROWS_WITH(loadcase::derive(c), "curve column 'kinetic' has 1 rows, the curve has 2");
  c = make_curve({0.0, 1e-4}, {0.2, std::nan("")});
  CHECK_THROWS_WITH(loadcase::derive(c), Catch::Contains("curve row 1 is not finite"));
  loadcase::DeriveOptions o;
  o.window_low = 0.6;
  CHECK_THROWS_WITH(loadcase::derive(make_curve({0.0}, {1.0}), o),
                    Catch::Contains("stiffness window [0.6, 0.5]"));
  o = {};
  o.drop_fraction = 0;
  CHECK_THROWS_WITH(loadcase::derive(make_curve({0.0}, {1.0}), o),
                    Catch::Contains("drop fraction"));
  // A curve that never rises above zero has no stiffness.
  const auto down = loadcase::derive(make_curve({0.0, 1e-4, 2e-4}, {0.0, -1.0, -2.0}));
  CHECK(down.peak_row == 0);
  CHECK(down.initial_stiffness.source == FitSource::none);
}

TEST_CASE("derived results as JSON", "[derived]") {
  const auto d = loadcase::derive(line_then(0.0, 5000, 1e-5, 240, {3.0}));
  const auto j = loadcase::to_json(d);
  CHECK(j["peak_row"] == 240);
  CHECK(j["peak_force"].get<double>() == d.peak_force);
  CHECK(j["initial_stiffness"]["source"] == "window");
  CHECK(j["initial_stiffness"]["slope"].get<double>() == d.initial_stiffness.slope);
  CHECK(j["n_load_drops"] == 1);
  CHECK(j["drop_rows"] == nlohmann::json::array({241}));
  const auto bend = loadcase::to_json(
      loadcase::bend_results(d, {.span = 60e-3, .outer_diameter = 10e-3, .wall = 1.5e-3}));
  CHECK(bend["youngs_modulus"].get<double>() == Approx(6.031928360371872e7));
  CHECK(bend["setup"]["poisson_ratio"] == 0.2);
  const auto shear = loadcase::to_json(
      loadcase::shear_results(d, {.stem_diameter = 8e-3, .area = 5e-5, .n_planes = 2}));
  CHECK(shear["setup"]["n_planes"] == 2);
  CHECK(shear["strength"].get<double>() == Approx(12.0 / 1e-4));
  CHECK(loadcase::to_json(loadcase::axial_results(d, {.gauge_length = 0.05, .area = 4e-5}))
            .contains("modulus"));
}
