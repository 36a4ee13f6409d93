// The gap diagnosis checked on its own: curve features of curves whose features are known in
// closed form, the multiple-comparison control against a hand computation, the expected range
// of normal samples, the effects at strength zero, the fixture compliance in series, and the
// linear attribution on problems whose answer is built in.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "diagnose/attribution.h"
#include "diagnose/dataset.h"
#include "diagnose/effects.h"
#include "diagnose/evaluate.h"
#include "diagnose/features.h"
#include "diagnose/gap.h"
#include "support.h"

namespace stalk::test {
namespace {

using namespace stalk::diagnose;

/// F(δ) sampled every 0.01 mm from 0 to `end` mm (SI out).
template <class F>
void sample(F f, double end_mm, std::vector<double>& d, std::vector<double>& force) {
  d.clear(), force.clear();
  for (int k = 0; 0.01 * k <= end_mm + 1e-9; ++k)
    d.push_back(1e-5 * k), force.push_back(f(0.01 * k));
}

TEST_CASE("features of a linear rise, a linear fall and a plateau", "[diagnose]") {
  // 100 N/mm to 100 N at 1 mm, falling at 80 N/mm to 20 N at 2 mm, then 20 N to 3 mm.
  std::vector<double> d, f;
  sample([](double x) { return x <= 1 ? 100 * x : x <= 2 ? 100 - 80 * (x - 1) : 20.0; }, 3, d, f);
  const FeatureValues v = curve_features(d, f);
  STALK_CHECK_REL(v[initial_stiffness], 1e5, 1e-9);
  STALK_CHECK_REL(v[onset_force], 100, 1e-12);  // the rise never leaves its line
  STALK_CHECK_REL(v[peak_force], 100, 1e-12);
  STALK_CHECK_REL(v[peak_displacement], 1e-3, 1e-9);
  STALK_CHECK_REL(v[work_to_peak], 0.05, 1e-9);
  // Failure at the first row with F ≤ 30 N: 1.88 mm (F = 29.6 N); W = 0.05 + ∫₁^1.88 F.
  STALK_CHECK_REL(v[work_to_failure], 0.05 + (100 * 0.88 - 40 * 0.88 * 0.88) * 1e-3, 1e-9);
  STALK_CHECK_REL(v[post_peak_slope], -8e4, 1e-9);
  STALK_CHECK_REL(v[residual_force], 20, 1e-12);
  CHECK(v[load_drops] == 1);
}

TEST_CASE("toe compensation measures from where the initial line meets zero force", "[diagnose]") {
  // A seating toe F = 5 N (δ/0.2 mm)² to 0.2 mm, then 100 N/mm to 100 N at 1.15 mm. The line
  // F = 100 δ − 15 meets zero force at δ₀ = 0.15 mm: from there the curve is the toe-free
  // rise of 100 N/mm to 100 N at 1 mm (peak displacement 1 mm, work to peak 0.05 J).
  std::vector<double> d, f;
  sample([](double x) { return x <= 0.2 ? 5 * (x / 0.2) * (x / 0.2) : 5 + 100 * (x - 0.2); }, 1.15,
         d, f);
  const FeatureValues v = curve_features(d, f);
  STALK_CHECK_REL(v[initial_stiffness], 1e5, 1e-9);
  STALK_CHECK_REL(v[peak_displacement], 1e-3, 1e-9);
  STALK_CHECK_REL(v[work_to_peak], 0.05, 1e-9);
  STALK_CHECK_REL(v[work_to_failure], 0.05, 1e-9);
  // Without it the toe counts: 1.15 mm, and ∫F of the toe (5 · 0.2/3 N·mm, trapezoidal) plus
  // the rise from 5 N to 100 N over 0.95 mm.
  FeatureOptions raw;
  raw.toe_compensation = false;
  const FeatureValues r = curve_features(d, f, raw);
  STALK_CHECK_REL(r[peak_displacement], 1.15e-3, 1e-9);
  STALK_CHECK_REL(r[work_to_peak], (5 * 0.2 / 3 + 52.5 * 0.95) * 1e-3, 1e-3);
  // A curve whose line meets zero force before its first row keeps its origin.
  std::vector<double> d2, f2;
  sample([](double x) { return x <= 1 ? 100 * x : 100.0; }, 1, d2, f2);
  STALK_CHECK_REL(curve_features(d2, f2)[peak_displacement], 1e-3, 1e-9);
}

TEST_CASE("the onset of non-linearity is where the curve leaves its initial line", "[diagnose]") {
  // Linear at 100 N/mm to 0.6 mm, then F = 60 + 100 u − 250 u² (u = δ − 0.6 mm): peak 70 N at
  // 0.8 mm; it leaves the line by 250 u² > 0.05 · 70 N first at u = 0.12 (row 0.72 mm).
  std::vector<double> d, f;
  sample(
      [](double x) {
        return x <= 0.6 ? 100 * x : 60 + 100 * (x - 0.6) - 250 * (x - 0.6) * (x - 0.6);
      },
      0.8, d, f);
  const FeatureValues v = curve_features(d, f);
  STALK_CHECK_REL(v[initial_stiffness], 1e5, 1e-9);
  STALK_CHECK_REL(v[peak_force], 70, 1e-12);
  STALK_CHECK_REL(v[onset_force], 60 + 12 - 3.6, 1e-9);
  // A curve that ends at its peak has no post-peak part: those features are absent.
  CHECK(std::isnan(v[post_peak_slope]));
  CHECK(std::isnan(v[residual_force]));
  CHECK_THROWS(curve_features({0.0, 0.0}, {1.0, 2.0}));
}

TEST_CASE("Benjamini-Hochberg and Holm against a hand computation", "[diagnose]") {
  // p = 0.01, 0.04, 0.03, 0.5 (m = 4). BH: q = 0.04, 0.0533, 0.0533, 0.5. Holm: 0.04, 0.09,
  // 0.09, 0.5 (0.08 raised to the 0.09 before it).
  std::vector<GapRow> rows(4);
  const double p[] = {0.01, 0.04, 0.03, 0.5};
  for (int k = 0; k < 4; ++k)
    rows[static_cast<std::size_t>(k)].p = p[k];
  control_rows(rows, Control::benjamini_hochberg, 0.05);
  STALK_CHECK_REL(rows[0].controlled, 0.04, 1e-12);
  STALK_CHECK_REL(rows[1].controlled, 4 * 0.04 / 3, 1e-12);
  STALK_CHECK_REL(rows[2].controlled, 4 * 0.04 / 3, 1e-12);
  STALK_CHECK_REL(rows[3].controlled, 0.5, 1e-12);
  CHECK(rows[0].flagged);
  CHECK_FALSE(rows[1].flagged);
  control_rows(rows, Control::holm, 0.05);
  STALK_CHECK_REL(rows[0].controlled, 0.04, 1e-12);
  STALK_CHECK_REL(rows[2].controlled, 0.09, 1e-12);
  STALK_CHECK_REL(rows[1].controlled, 0.09, 1e-12);
  STALK_CHECK_REL(rows[3].controlled, 0.5, 1e-12);
}

TEST_CASE("z, closure and the information criteria", "[diagnose]") {
  std::vector<GapRow> rows(1);
  rows[0].measured = 100, rows[0].measured_sd = 10, rows[0].n = 4, rows[0].simulated = 110;
  score_rows(rows);
  STALK_CHECK_REL(rows[0].se, 5, 1e-12);
  STALK_CHECK_REL(rows[0].z, 2, 1e-12);
  // Four replicates: Student's t with 3 degrees of freedom, 2 P(t_3 > 2) = 0.139 (not the
  // normal 0.0455).
  CHECK(rows[0].dof == 3.0);
  STALK_CHECK_REL(
      rows[0].p, 2 * (0.5 - std::atan(2 / std::sqrt(3.0)) / M_PI - 2 * std::sqrt(3.0) / (7 * M_PI)),
      1e-9);  // 2 P(t_3 > t) = 1 − (2/π)(atan(t/√3) + √3 t/(3 + t²))
  STALK_CHECK_REL(rows[0].relative_error, 0.1, 1e-12);
  // An assumed SD is known: the normal reference.
  rows[0].sd_assumed = true;
  score_rows(rows);
  CHECK(std::isinf(rows[0].dof));
  STALK_CHECK_REL(rows[0].p, 0.0455002638963584, 1e-9);  // 2 (1 − Φ(2))
  // Simulated replicates add their own degrees of freedom (Welch–Satterthwaite):
  // a = 0.5²/4, b = 0.3²/3, ν = (a + b)²/(a²/3 + b²/2) = 4.8835.
  rows[0].sd_assumed = false, rows[0].measured_sd = 0.5, rows[0].simulated_sd = 0.3;
  rows[0].n_simulated = 3;
  score_rows(rows);
  STALK_CHECK_REL(rows[0].dof, 4.88347205707491, 1e-12);
  // A resolution SD is known: it adds to the SE and to Welch's numerator only,
  // ν = (a + b + d)²/(a²/3 + b²/2) with d = 0.4² (the same a, b).
  rows[0].resolution_shift = -0.4;  // its sign does not enter a row's own SE
  score_rows(rows);
  const double a = 0.25 / 4, b = 0.09 / 3, d = 0.16;
  STALK_CHECK_REL(rows[0].se, std::sqrt(a + b + d), 1e-12);
  STALK_CHECK_REL(rows[0].z, 10 / std::sqrt(a + b + d), 1e-12);
  STALK_CHECK_REL(rows[0].dof, (a + b + d) * (a + b + d) / (a * a / 3 + b * b / 2), 1e-12);
  // With neither SD estimated from replicates the reference stays normal.
  rows[0].sd_assumed = true, rows[0].n_simulated = 1;
  score_rows(rows);
  CHECK(std::isinf(rows[0].dof));
  STALK_CHECK_REL(rows[0].se, std::sqrt(a + d), 1e-12);
  rows[0].resolution_shift = 0.0;
  STALK_CHECK_REL(closure(30, 10, 10), 1.0, 1e-12);
  STALK_CHECK_REL(closure(30, 20, 10), 0.5, 1e-12);
  CHECK(std::isnan(closure(8, 4, 10)));  // within the floor: nothing to close
  STALK_CHECK_REL(aicc(10, 2, 10), 10 + 4 + 12.0 / 7, 1e-12);
  STALK_CHECK_REL(bic(10, 2, 10), 10 + 2 * std::log(10.0), 1e-12);
  STALK_CHECK_REL(chi_square_tail(3.841458820694124, 1), 0.05, 1e-9);
}

TEST_CASE("the resolution shift is the change recalibration cannot take up", "[diagnose]") {
  // Three fitted rows of case 0 (SE 0.5, 2, 4) and two held-out rows of case 1 (SE 2, 1).
  // The particles × k change the fitted rows by (1, 0, 4), (2, 0, 1) in SEs; J's one column
  // (1, 1, 0) takes up (1, 1, 0) of it with δ = 1, leaving (1, −1, 1): d = (0.5, −2, 4), with
  // its signs. A held-out row keeps its change less what δ moves it by, in its SE:
  // −3 − 2·(2·1) = −7 for J_held = 2 (the whole −3 without a held-out J); a row without a
  // value in the scaled run gets 0 and a note.
  std::vector<GapRow> rows(5);
  const double se[] = {0.5, 2.0, 4.0, 2.0, 1.0};
  const double base[] = {10, 20, 30, 40, 50}, scaled[] = {11, 20, 34, 37, std::nan("")};
  diagnose::PointValues v0(2), v1(2);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    rows[r].load_case = r < 3 ? 0 : 1, rows[r].held_out = r >= 3;
    rows[r].name = "q" + std::to_string(r), rows[r].case_name = r < 3 ? "c0" : "c1";
    rows[r].se = se[r], rows[r].simulated = base[r];
    v0[rows[r].load_case].push_back({base[r]});
    v1[rows[r].load_case].push_back({scaled[r]});
  }
  diagnose::Diagnosis d;
  d.resolution = 1.1;
  Eigen::MatrixXd jac(3, 1), jac_held(2, 1);
  jac << 1, 1, 0;
  jac_held << 2, 1;
  const std::vector<int> held{3, 4};
  std::vector<std::string> notes;
  const auto sd =
      diagnose::resolution_shift(d, rows, {0, 1, 2}, jac, held, jac_held, v0, v1, notes);
  REQUIRE(sd.size() == 2);
  REQUIRE(sd[0].size() == 3);
  REQUIRE(sd[1].size() == 2);
  STALK_CHECK_REL(sd[0][0], 0.5, 1e-12);
  STALK_CHECK_REL(sd[0][1], -2.0, 1e-12);
  STALK_CHECK_REL(sd[0][2], 4.0, 1e-12);
  STALK_CHECK_REL(sd[1][0], -7.0, 1e-12);
  CHECK(sd[1][1] == 0.0);
  REQUIRE(notes.size() == 1);
  CHECK(notes[0].find("q4 in c1 has no value") != std::string::npos);
  // Without the held-out rows listed, they keep their whole change.
  notes.clear();
  const auto apart =
      diagnose::resolution_shift(d, rows, {0, 1, 2}, jac, {}, Eigen::MatrixXd(0, 1), v0, v1, notes);
  STALK_CHECK_REL(apart[1][0], -3.0, 1e-12);
  STALK_CHECK_REL(apart[0][1], -2.0, 1e-12);
  // Without a column to absorb it, every row keeps its whole change.
  notes.clear();
  const auto whole = diagnose::resolution_shift(d, rows, {0, 1, 2}, Eigen::MatrixXd(3, 0), held,
                                                Eigen::MatrixXd(2, 0), v0, v1, notes);
  STALK_CHECK_REL(whole[0][0], 1.0, 1e-12);
  CHECK(whole[0][1] == 0.0);
  STALK_CHECK_REL(whole[0][2], 4.0, 1e-12);
  STALK_CHECK_REL(whole[1][0], -3.0, 1e-12);
  // A column below the attribution's floor (σ ln 3 < 1: bounded recalibration cannot follow
  // it) takes nothing up, in the fitted rows or the held-out ones.
  Eigen::MatrixXd weak(3, 1);
  weak << 0.5, 0, 0;
  const auto floor =
      diagnose::resolution_shift(d, rows, {0, 1, 2}, weak, held, jac_held, v0, v1, notes);
  STALK_CHECK_REL(floor[0][0], 1.0, 1e-12);
  STALK_CHECK_REL(floor[0][2], 4.0, 1e-12);
  STALK_CHECK_REL(floor[1][0], -3.0, 1e-12);
  // A fitted row without a value takes no part: the other two are projected alone, on J's
  // rows there, (2, 1) off (1, 0) with δ = 2, leaving (0, 1), and the held-out row becomes
  // −3 − 2·(2·2) = −11; the row itself gets 0 and a note.
  notes.clear();
  v1[0][1] = {std::nan("")};
  const auto missing =
      diagnose::resolution_shift(d, rows, {0, 1, 2}, jac, held, jac_held, v0, v1, notes);
  CHECK(missing[0][0] == Approx(0.0).margin(1e-12));
  CHECK(missing[0][1] == 0.0);
  STALK_CHECK_REL(missing[0][2], 4.0, 1e-12);
  STALK_CHECK_REL(missing[1][0], -11.0, 1e-12);
  REQUIRE(notes.size() == 2);
  CHECK(notes[0].find("q1 in c0 has no value") != std::string::npos);
}

TEST_CASE("joint resolution shifts enter every χ² as a rank-one covariance", "[diagnose]") {
  // Four fitted rows and two held-out ones, SE⁰ from four replicates, shifts d one direction:
  // C = diag(SE⁰²) + d dᵀ over each block, and every χ² is Δᵀ C⁻¹ Δ (Δ = simulated − measured).
  std::vector<GapRow> rows(6);
  const double sd[] = {1.0, 2.0, 0.5, 4.0, 1.0, 2.0}, shift[] = {0.3, -1.2, 0.0, 2.0, 0.7, -0.5};
  const double gap[] = {0.9, -1.5, 0.4, 3.0, 2.0, 1.0};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    rows[r].held_out = r >= 4, rows[r].measured = 10.0 * (1 + r);
    rows[r].measured_sd = sd[r], rows[r].n = 4, rows[r].sd_assumed = true;
    rows[r].simulated = rows[r].measured + gap[r];
    rows[r].resolution_shift = shift[r], rows[r].resolution_joint = true;
  }
  score_rows(rows);
  // Δᵀ C⁻¹ Δ by a direct solve over the rows first … first + n − 1.
  const auto direct = [&](int first, int n) {
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd dv(n), delta(n);
    for (int i = 0; i < n; ++i) {
      const auto& r = rows[static_cast<std::size_t>(first + i)];
      c(i, i) = sd[first + i] * sd[first + i] / 4, dv(i) = shift[first + i];
      delta(i) = r.simulated - r.measured;
    }
    c += dv * dv.transpose();
    return delta.dot(c.ldlt().solve(delta));
  };
  int n = 0;
  STALK_CHECK_REL(chi_square(rows, false, n), direct(0, 4), 1e-12);
  CHECK(n == 4);
  STALK_CHECK_REL(chi_square(rows, true, n), direct(4, 2), 1e-12);  // a block of its own
  CHECK(n == 2);
  // The table's SE is C's diagonal; W whitens it: W R Wᵀ = I, R = C in the table's SE units.
  const std::vector<int> which = scored_rows(rows, false);
  Eigen::MatrixXd corr(4, 4);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k)
      corr(i, k) = ((i == k ? sd[i] * sd[i] / 4 : 0.0) + shift[i] * shift[k]) /
                   (rows[static_cast<std::size_t>(i)].se * rows[static_cast<std::size_t>(k)].se);
  for (int i = 0; i < 4; ++i)
    STALK_CHECK_REL(corr(i, i), 1.0, 1e-12);
  const Eigen::MatrixXd w = whitening(rows, which);
  CHECK((w * corr * w.transpose() - Eigen::MatrixXd::Identity(4, 4)).norm() < 1e-12);
  // A gap along the shifts, Δ = α d, is discounted to α² |h|²/(1 + |h|²), h = d/SE⁰; one
  // orthogonal to h in SE⁰ units keeps its whole Σ z⁰².
  double hh = 0;
  Eigen::VectorXd h(4);
  for (int i = 0; i < 4; ++i)
    h(i) = shift[i] / (sd[i] / 2), hh += h(i) * h(i);
  const double alpha = 2.5;
  for (std::size_t r = 0; r < 4; ++r)
    rows[r].simulated = rows[r].measured + alpha * shift[r];
  score_rows(rows);
  STALK_CHECK_REL(chi_square(rows, false, n), alpha * alpha * hh / (1 + hh), 1e-12);
  STALK_CHECK_REL(chi_square_t(rows, false), alpha * alpha * hh / (1 + hh), 1e-12);  // ν = ∞
  // z⁰ = (h₁, −h₀, 3, 0) is orthogonal to h = (h₀, h₁, 0, h₃): row 2 has no shift.
  const double z0[] = {h(1), -h(0), 3.0, 0.0};
  for (std::size_t r = 0; r < 4; ++r)
    rows[r].simulated = rows[r].measured + z0[r] * sd[r] / 2;
  score_rows(rows);
  STALK_CHECK_REL(chi_square(rows, false, n), h(1) * h(1) + h(0) * h(0) + 9.0, 1e-12);
  // Replicate SDs (n = 4, ν⁰ = 3): χ²_t scores each whitened component for ν⁰,
  // w = (I − c ĥ ĥᵀ) z⁰ with c = 1 − 1/√(1 + |h|²), formed here by hand.
  for (std::size_t r = 0; r < 4; ++r)
    rows[r].simulated = rows[r].measured + gap[r];
  for (GapRow& r : rows)
    r.sd_assumed = false;
  score_rows(rows);
  Eigen::VectorXd zr(4);
  for (int i = 0; i < 4; ++i)
    zr(i) = gap[i] / (sd[i] / 2);
  const double c = 1 - 1 / std::sqrt(1 + hh);
  const Eigen::VectorXd wz = zr - c * h * (h.dot(zr) / hh);
  STALK_CHECK_REL(wz.squaredNorm(), direct(0, 4), 1e-12);
  double expected_t = 0;
  for (int i = 0; i < 4; ++i)
    expected_t += normal_score(wz(i), 3.0) * normal_score(wz(i), 3.0);
  STALK_CHECK_REL(chi_square_t(rows, false), expected_t, 1e-12);
  // Independent shifts: χ² = Σ z², χ²_t = Σ q² of the rows' own z and ν (with s_d), W = I.
  for (GapRow& r : rows)
    r.resolution_joint = false;
  score_rows(rows);
  double sum_z = 0, sum_q = 0;
  for (std::size_t r = 0; r < 4; ++r) {
    sum_z += rows[r].z * rows[r].z;
    sum_q += normal_score(rows[r].z, rows[r].dof) * normal_score(rows[r].z, rows[r].dof);
  }
  CHECK(rows[0].dof > 3.0);  // s_d known: Welch's ν above the replicates' 3
  STALK_CHECK_REL(chi_square(rows, false, n), sum_z, 1e-12);
  STALK_CHECK_REL(chi_square_t(rows, false), sum_q, 1e-12);
  CHECK(whitening(rows, which).isIdentity(0.0));
  // A row with a joint shift but an SD of 0 stays out of h: an independent row of SE |d|.
  for (GapRow& r : rows)
    r.resolution_joint = true;
  rows[0].measured_sd = 0.0;
  score_rows(rows);
  STALK_CHECK_REL(rows[0].se, 0.3, 1e-12);
  Eigen::VectorXd rest(3), rest_shift(3);
  double rest_chi2 = 0;
  {
    Eigen::MatrixXd cr = Eigen::MatrixXd::Zero(3, 3);
    for (int i = 1; i < 4; ++i)
      cr(i - 1, i - 1) = sd[i] * sd[i] / 4, rest_shift(i - 1) = shift[i], rest(i - 1) = gap[i];
    cr += rest_shift * rest_shift.transpose();
    rest_chi2 = rest.dot(cr.ldlt().solve(rest));
  }
  STALK_CHECK_REL(chi_square(rows, false, n), 0.81 / 0.09 + rest_chi2, 1e-12);
}

TEST_CASE("χ²_t with joint resolution shifts rejects a right model at about α", "[diagnose]") {
  // Ten rows, each the mean of four replicates x ~ N(0, 1) (SD estimated), the model off by
  // d a with a ~ N(0, 1): the covariance C of the rank-one form. χ²_t against χ²_10 at 0.05
  // must reject about 5 % of the draws, whether the shifts are small or many SEs.
  std::mt19937_64 rng(20261214);
  std::normal_distribution<double> normal;
  const double critical = 18.307038053275146;  // χ²_10 at 0.95
  for (const double scale : {1.0, 10.0}) {
    std::vector<GapRow> rows(10);
    int rejected = 0;
    const int draws = 4000;
    for (int k = 0; k < draws; ++k) {
      const double a = normal(rng);
      for (std::size_t i = 0; i < rows.size(); ++i) {
        GapRow& r = rows[i];
        double sum = 0, sum2 = 0;
        for (int j = 0; j < 4; ++j) {
          const double x = normal(rng);
          sum += x, sum2 += x * x;
        }
        r.n = 4, r.measured = sum / 4;
        r.measured_sd = std::sqrt((sum2 - sum * sum / 4) / 3);
        const double d = scale * 0.5 * (i % 2 ? 1.0 : -1.0) * (0.5 + 0.1 * static_cast<double>(i));
        r.resolution_shift = d, r.resolution_joint = true, r.simulated = d * a;
      }
      score_rows(rows);
      if (chi_square_t(rows, false) > critical) ++rejected;
    }
    const double rate = static_cast<double>(rejected) / draws;
    INFO("shifts " << scale << " replicate SEs: rejected " << rate);
    CHECK(rate > 0.035);
    CHECK(rate < 0.065);
  }
}

TEST_CASE("the normal score of a t statistic", "[diagnose]") {
  // The 97.5 % point of t_3 has the p of the normal's 97.5 % point.
  STALK_CHECK_REL(normal_score(3.1824463052842638, 3), 1.9599639845400545, 1e-9);
  // t_2: 2 P(t_2 > 2) = 1 − 2/√6, whose normal score is 1.33005.
  STALK_CHECK_REL(normal_score(-2.0, 2), 1.3300450792132876, 1e-9);
  // A row at z = 10 from four replicates is as likely as a normal one at 3.07.
  STALK_CHECK_REL(normal_score(10.0, 3), 3.071705073078868, 1e-9);
  CHECK(normal_score(-2.5, std::numeric_limits<double>::infinity()) == 2.5);
  // Where the t tail underflows the score stays at that of the least double, not |z|.
  const double far = normal_score(1e6, 100);
  CHECK(far > 38);
  CHECK(far < 39);
  CHECK(normal_score(1e3, 100) <= far);
  // χ²_t sums the scores of the rows with a z.
  std::vector<GapRow> rows(3);
  rows[0].z = 10.0, rows[0].dof = 3;
  rows[1].z = 2.0, rows[1].dof = std::numeric_limits<double>::infinity();
  rows[2].z = std::nan("");
  STALK_CHECK_REL(chi_square_t(rows, false), 3.071705073078868 * 3.071705073078868 + 4.0, 1e-9);
}

TEST_CASE("the expected range of normal samples", "[diagnose]") {
  STALK_CHECK_REL(expected_normal_range(2), 2 / std::sqrt(M_PI), 1e-3);  // 1.128
  STALK_CHECK_REL(expected_normal_range(10), 3.078, 1e-12);
  // Beyond the table the approximation continues it smoothly (d₂(25) = 3.931 in the tables).
  STALK_CHECK_REL(expected_normal_range(25), 3.931, 0.01);
}

TEST_CASE("every effect at strength zero is the base model", "[diagnose]") {
  specimen::SpecimenSpec sp;
  sp.length = 0.08;
  sp.layers = {{"bast", 0, 1}, {"core", 1, 1}};
  sp.bonds.normal_stiffness = 1e10, sp.bonds.shear_stiffness = 8e9;
  sp.bonds.critical_normal_stress = 2e7, sp.bonds.critical_shear_stress = 2e7;
  sp.bonds.radius = 1e-3;
  sp.families = {{"bast-bast", {0, 0}, {}}, {"core-core", {1, 1}, {}}, {"bast-core", {0, 1}, {}}};
  specimen::NodeSpec node;
  node.position = 0.02, node.length = 0.006;
  sp.nodes = {node};
  sp.outline.diameter_x = sp.outline.diameter_y = 0.01;
  BaseModel base{&sp, 0.04, 0.0};
  base.moisture = 0.86, base.reference_moisture = 0.83;
  for (const EffectInfo& e : effect_library()) {
    INFO(e.name);
    std::string why;
    const auto zero = effect_overrides(e, 0.0, base, why);
    REQUIRE(zero);
    CHECK(zero->empty());
    if (e.kind == EffectKind::overrides) {
      const auto on = effect_overrides(e, e.reference, base, why);
      REQUIRE(on);
      CHECK_FALSE(on->empty());
    }
  }
  std::string why;
  const auto weak = effect_overrides(*find_effect("weak_interface"), 0.5, base, why);
  REQUIRE(weak);
  CHECK(weak->front() == "specimen.bonds.families[2].normal_stiffness=5000000000 N/m^3");
  const auto node_moved = effect_overrides(*find_effect("node_at_load"), 1.0, base, why);
  CHECK(node_moved->front() == "specimen.nodes[0].position=40 mm");
  sp.nodes.clear();
  CHECK_FALSE(effect_overrides(*find_effect("node_at_load"), 1.0, base, why));
  CHECK(why == "the specimen has no node");
  // The outline effects replace the whole outline map, so they carry what they leave alone.
  sp.outline.bow = 0.5e-3;
  const auto tapered = effect_overrides(*find_effect("taper"), 0.1, base, why);
  CHECK(tapered->front() ==
        "specimen.outline={shape: circle, diameter: 10 mm, end_scale: 0.9, "
        "bow: 0.5 mm}");
  const auto flat = effect_overrides(*find_effect("ellipticity"), 0.1, base, why);
  CHECK(flat->front() ==
        "specimen.outline={shape: ellipse, diameter_x: 11.11111111 mm, "
        "diameter_y: 9 mm, end_scale: 1, bow: 0.5 mm}");
  sp.outline.bow = 0.0;
  const auto fibres = effect_overrides(*find_effect("anisotropy"), 0.5, base, why);
  CHECK(fibres->front() == "specimen.bonds.anisotropy={stiffness_ratio: 1.5, strength_ratio: 1.5}");
  // Moisture: the case's mean content against the calibration cases', sensitivity k₀ + s.
  const auto wet = effect_overrides(*find_effect("moisture"), 0.05, base, why);
  CHECK(wet->front() ==
        "specimen.moisture={content: 0.86, reference: 0.83, "
        "stiffness_sensitivity: 0.05, strength_sensitivity: 0.05}");
  sp.moisture.given = true, sp.moisture.reference = 0.8, sp.moisture.strength_sensitivity = 0.01;
  const auto own = effect_overrides(*find_effect("moisture"), 0.05, base, why);
  CHECK(own->front() ==
        "specimen.moisture={content: 0.86, reference: 0.8, "
        "stiffness_sensitivity: 0.05, strength_sensitivity: 0.06}");
  sp.moisture = {};
  base.moisture = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(effect_overrides(*find_effect("moisture"), 0.0, base, why));
  CHECK(why == "this load case's specimens do not all give a moisture content");
  base.moisture = 0.86, base.reference_moisture = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(effect_overrides(*find_effect("moisture"), 0.05, base, why));
  CHECK(why == "the calibration load cases' specimens give no moisture content");
}

TEST_CASE("the Weibull modulus of a coefficient of variation", "[diagnose]") {
  // CV(m) = √(Γ(1 + 2/m)/Γ(1 + 1/m)² − 1): m = 10 gives 0.120310, m = 3 gives 0.363447.
  STALK_CHECK_REL(weibull_modulus_for_cv(0.1203102189311583), 10, 1e-6);
  STALK_CHECK_REL(weibull_modulus_for_cv(0.36344650325229244), 3, 1e-6);
}

TEST_CASE("a compliance in series with a linear specimen", "[diagnose]") {
  // k in series with 1/c: k' = k/(1 + c k). k = 1e5 N/m, c = 5e-6 m/N: k' = 1e5/1.5.
  std::vector<double> d, f, d2, f2;
  sample([](double x) { return 100 * x; }, 1, d, f);
  compliant_curve(d, f, 5e-6, d2, f2);
  STALK_CHECK_REL(curve_features(d2, f2)[initial_stiffness], 1e5 / 1.5, 1e-9);
  // A load drop faster than 1/c springs back at a standing machine: those rows go.
  compliant_curve({0, 1e-3, 1.01e-3}, {0, 100, 10}, 5e-6, d2, f2);
  CHECK(d2.size() == 2);
}

/// A linear problem with a known answer: N quantities, 2 base parameters, 3 effects.
struct Problem {
  Eigen::MatrixXd j, s;
  std::vector<EffectRange> ranges{3, EffectRange{-10, 10, true}};
  Problem() {
    std::mt19937 rng(42);
    std::normal_distribution<double> g;
    j.resize(12, 2), s.resize(12, 3);
    for (int i = 0; i < 12; ++i) {
      for (int k = 0; k < 2; ++k)
        j(i, k) = 3 * g(rng);
      for (int k = 0; k < 3; ++k)
        s(i, k) = 3 * g(rng);
    }
  }
};

TEST_CASE("the attribution names the effect built into the residual", "[diagnose]") {
  const Problem pb;
  Eigen::VectorXd b(2);
  b << 0.3, -0.2;
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  Eigen::VectorXd noise(12);
  for (int i = 0; i < 12; ++i)
    noise(i) = g(rng);
  SECTION("an effect at strength 2 on top of a base offset") {
    const Eigen::VectorXd r = pb.j * b + pb.s.col(1) * 2.0 + 0.1 * noise;
    const Attribution a = attribute(r, pb.j, pb.s, pb.ranges, 0.05);
    CHECK(a.rank == 2);
    CHECK(a.verdict == "explained");
    CHECK(a.best == 1);
    CHECK(a.ranking.front() == 1);
    CHECK(std::abs(a.scores[1].strength - 2.0) < 0.1);
    CHECK(a.scores[1].match > 0.99);
    // The step that goes with it recovers the base offset.
    const Eigen::VectorXd step = a.step_with(1, a.scores[1].strength);
    CHECK(std::abs(step(0) - 0.3) < 0.05);
    CHECK(std::abs(step(1) + 0.2) < 0.05);
  }
  SECTION("a base offset alone is consistent once recalibrated") {
    const Eigen::VectorXd r = pb.j * b + 0.5 * noise;
    const Attribution a = attribute(r, pb.j, pb.s, pb.ranges, 0.05);
    CHECK(a.verdict == "consistent");
    CHECK(a.best == -1);
    CHECK(a.chi2_recalibrated < a.chi2_base);
  }
  SECTION("a gap no candidate has is unexplained") {
    // A residual orthogonal to the base and to every signature.
    Eigen::MatrixXd all(12, 5);
    all << pb.j, pb.s;
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(all);
    const Eigen::MatrixXd q = qr.householderQ();
    const Eigen::VectorXd r = 8.0 * q.col(7);
    const Attribution a = attribute(r, pb.j, pb.s, pb.ranges, 0.05);
    CHECK(a.verdict == "unexplained");
    for (const EffectScore& s : a.scores)
      CHECK(s.delta_chi2 < 1e-9);
  }
  SECTION("a one-sided effect cannot explain a residual of the other sign") {
    std::vector<EffectRange> ranges = pb.ranges;
    ranges[1] = {0, 10, true};
    const Eigen::VectorXd r = pb.s.col(1) * -2.0;
    const Attribution a = attribute(r, pb.j, pb.s, ranges, 0.05);
    CHECK(a.scores[1].strength == 0.0);
    CHECK(a.scores[1].at_bound);
    CHECK(a.scores[1].delta_chi2 == 0.0);
  }
  SECTION("an effect the base parameters absorb is not identifiable") {
    Eigen::MatrixXd s = pb.s;
    s.col(2) = pb.j.col(0) * 2.0;
    const Attribution a = attribute(pb.j * b, pb.j, s, pb.ranges, 0.05);
    CHECK_FALSE(a.scores[2].applies);
    // Confusion is symmetric with ones on the diagonal of the effects that apply.
    CHECK(a.confusion(0, 0) == Approx(1.0));
    CHECK(a.confusion(0, 1) == Approx(a.confusion(1, 0)));
  }
}

}  // namespace
}  // namespace stalk::test
