// The truths' strengths per replicate SD (blind.h, docs/theory.md §24.2): the linear levels,
// and with truth.refit the levels after a refit of the truth model's absorbed parameters.
#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "diagnose/attribution.h"
#include "diagnose/evaluate.h"
#include "diagnose/refit.h"
#include "diagnose/truth_model.h"

namespace stalk::diagnose::truth_detail {
namespace {

/// The level of a point in replicate SDs: the shift of the compared rows from the nominal
/// truth model, each row in its replicate SD, that recalibrating the absorbed base parameters
/// cannot take up. d_i = (y_i − y₀_i)/SD_i; J the rows' change per unit log-parameter (same
/// units); L = ‖d − J J⁺ d‖₂ over the rows where d and J are finite. `row` names the row with
/// the largest share of what is left.
struct RowScale {
  std::vector<int> features;
  std::vector<FeatureValues> base, sd;          ///< per load case
  std::vector<std::vector<FeatureValues>> jac;  ///< per absorbed parameter, per load case
  std::vector<double> log_steps;                ///< per absorbed parameter, ln(1 + h_j)

  /// The rows where a point's shift and every sensitivity are finite, the shift d and J there.
  struct Rows {
    std::vector<std::pair<std::size_t, std::size_t>> at;  ///< (load case, feature) of each
    Eigen::VectorXd d;
    Eigen::MatrixXd j;
  };

  double shift(const std::vector<FeatureValues>& with, std::size_t c, std::size_t k) const {
    return (with[c][k] - base[c][k]) / sd[c][k];
  }

  Rows rows(const std::vector<FeatureValues>& with) const {
    Rows r;
    for (std::size_t c = 0; c < base.size(); ++c)
      for (const int f : features) {
        const auto k = static_cast<std::size_t>(f);
        const bool finite = std::isfinite(shift(with, c, k)) && sd[c][k] > 0 &&
                            std::all_of(jac.begin(), jac.end(), [&](const auto& column) {
                              return std::isfinite(column[c][k]);
                            });
        if (finite) r.at.emplace_back(c, k);
      }
    const auto n = static_cast<Eigen::Index>(r.at.size());
    r.d.resize(n);
    r.j.resize(n, static_cast<Eigen::Index>(jac.size()));
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto [c, k] = r.at[static_cast<std::size_t>(i)];
      r.d(i) = shift(with, c, k);
      for (Eigen::Index p = 0; p < r.j.cols(); ++p)
        r.j(i, p) = jac[static_cast<std::size_t>(p)][c][k];
    }
    return r;
  }

  /// The shift of `with` on the rows of r; false where one of them is not finite.
  bool shift_on(const std::vector<FeatureValues>& with, const Rows& r, Eigen::VectorXd& g) const {
    g.resize(static_cast<Eigen::Index>(r.at.size()));
    for (std::size_t i = 0; i < r.at.size(); ++i)
      g(static_cast<Eigen::Index>(i)) = shift(with, r.at[i].first, r.at[i].second);
    return g.allFinite();
  }

  double level(const TruthModel& t, const std::vector<FeatureValues>& with,
               std::string* row) const {
    const Rows r = rows(with);
    if (r.at.empty()) return 0.0;
    const Eigen::VectorXd left = unabsorbed(r.d, r.j);
    if (row != nullptr) {
      Eigen::Index most = 0;
      left.cwiseAbs().maxCoeff(&most);
      const auto [c, k] = r.at[static_cast<std::size_t>(most)];
      *row = fmt::format("{} {}", t.d.cases[c].data, kFeatures[k].name);
    }
    return left.norm();
  }
};

/// The runs of the truths' scales: the truth effects (the library's, then the outside ones),
/// their points and the features of their runs.
struct ScaleRuns {
  const BlindTest& b;
  const TruthModel& t;
  const material::Library& library;
  const DiagnosisControl& control;
  std::vector<const EffectInfo*> truths;
  Evaluator ev;
  int n_cases;

  ScaleRuns(const BlindTest& bt, const TruthModel& tm, const material::Library& lib,
            const DiagnosisControl& ctl)
      : b(bt),
        t(tm),
        library(lib),
        control(ctl),
        truths(bt.effects),
        ev(tm.d, lib),
        n_cases(static_cast<int>(tm.d.cases.size())) {
    truths.insert(truths.end(), bt.outside.begin(), bt.outside.end());
  }

  /// Each truth at its strength as a point of `points` (a curve transform: the nominal point
  /// 0; a NaN strength: none, −1), its index returned.
  std::vector<int> effect_points(const std::vector<double>& strengths,
                                 std::vector<std::vector<std::vector<std::string>>>& points) const {
    std::vector<int> at;
    for (std::size_t k = 0; k < truths.size(); ++k) {
      if (!std::isfinite(strengths[k])) {
        at.push_back(-1);
        continue;
      }
      if (truths[k]->kind == EffectKind::curve_transform) {
        at.push_back(0);
        continue;
      }
      std::vector<std::vector<std::string>> per_case;
      for (int c = 0; c < n_cases; ++c)
        per_case.push_back(truth_effect(b, t, library, truths[k], strengths[k], c, {}));
      at.push_back(static_cast<int>(points.size()));
      points.push_back(per_case);
    }
    return at;
  }

  /// The features of point p's runs in `f`, as the lab records them with effect e at s.
  std::vector<FeatureValues> features_at(const std::filesystem::path& f, int p, const EffectInfo* e,
                                         double s) const {
    std::vector<FeatureValues> v;
    const double compliance =
        e != nullptr && e->kind == EffectKind::curve_transform ? s * kComplianceUnit : 0.0;
    for (int c = 0; c < n_cases; ++c)
      v.push_back(run_features(ev.run_folder(f, p, c), b, t, c, compliance, nullptr));
    return v;
  }

  /// The base model with the absorbed parameters at p_j e^{x_j}, as a point (every load case).
  std::vector<std::vector<std::string>> parameter_point(const Eigen::VectorXd& x) const {
    std::vector<std::vector<std::string>> per_case;
    for (int c = 0; c < n_cases; ++c)
      per_case.push_back(ev.parameters(c, x));
    return per_case;
  }

  void run(const std::vector<std::vector<std::vector<std::string>>>& points,
           const std::filesystem::path& f, const std::string& what) const {
    (void)ev.run(point_study(t.d, points), f, control, what);
  }
};

/// The levels after the refit (theory §24.2) of the truths at `strengths` (NaN: not run): one
/// run of the truths (folder/truths), then per step one run of every refit's next point
/// (folder/step<m>) and, before the next step, the sensitivities at the best point of each
/// refit whose step showed its model poor (folder/step<m>_sensitivities: each absorbed
/// parameter ln(1 + h_j) up, or down where that passes the bound). A truth whose next point is
/// its best, or whose run leaves a row without a value, stops there.
std::vector<double> refitted_levels(const ScaleRuns& sr, const RowScale& rs,
                                    const std::vector<double>& strengths,
                                    const std::filesystem::path& folder, const std::string& what) {
  using Points = std::vector<std::vector<std::vector<std::string>>>;
  const std::size_t n = sr.truths.size();
  const auto n_absorb = static_cast<Eigen::Index>(rs.log_steps.size());
  Points pts{{{}}};
  const std::vector<int> at = sr.effect_points(strengths, pts);
  sr.run(pts, folder / "truths", what);
  std::vector<RowScale::Rows> rows(n);
  std::vector<std::optional<Refit>> fits(n);
  std::vector<bool> stopped(n, true);
  for (std::size_t k = 0; k < n; ++k)
    if (at[k] >= 0) {
      rows[k] = rs.rows(sr.features_at(folder / "truths", at[k], sr.truths[k], strengths[k]));
      fits[k].emplace(rows[k].d, rows[k].j, kParameterHalfRange);
      stopped[k] = rows[k].at.empty();
    }
  for (int m = 1; m <= sr.b.truth.refit; ++m) {
    // The sensitivities at the best point of every refit whose model the last step showed poor.
    Points sens;
    std::vector<int> sens_at(n, -1);
    std::vector<Eigen::VectorXd> h(n);
    for (std::size_t k = 0; k < n; ++k) {
      if (stopped[k] || !fits[k]->poor()) continue;
      sens_at[k] = static_cast<int>(sens.size());
      h[k].resize(n_absorb);
      for (Eigen::Index j = 0; j < n_absorb; ++j) {
        Eigen::VectorXd x = fits[k]->best();
        const double step = rs.log_steps[static_cast<std::size_t>(j)];
        h[k](j) = x(j) + step <= kParameterHalfRange ? step : -step;
        x(j) += h[k](j);
        sens.push_back(sr.parameter_point(x));
      }
    }
    if (!sens.empty()) {
      const std::filesystem::path f = folder / fmt::format("step{}_sensitivities", m - 1);
      sr.run(sens, f, fmt::format("{}, refit sensitivities {}", what, m - 1));
      for (std::size_t k = 0; k < n; ++k) {
        if (sens_at[k] < 0) continue;
        Eigen::MatrixXd j(static_cast<Eigen::Index>(rows[k].at.size()), n_absorb);
        Eigen::VectorXd g;
        bool finite = true;
        for (Eigen::Index p = 0; p < n_absorb && finite; ++p) {
          finite = rs.shift_on(sr.features_at(f, sens_at[k] + static_cast<int>(p), nullptr, 0.0),
                               rows[k], g);
          j.col(p) = (g - (rows[k].d - fits[k]->residual())) / h[k](p);
        }
        if (finite) fits[k]->linearise(j);  // else the secant model goes on
      }
    }
    // One step of every refit.
    Points step;
    std::vector<int> step_at(n, -1);
    std::vector<Eigen::VectorXd> x(n);
    for (std::size_t k = 0; k < n; ++k) {
      if (stopped[k]) continue;
      x[k] = fits[k]->proposal();
      if (x[k] == fits[k]->best()) {  // nothing left to run
        stopped[k] = true;
        continue;
      }
      step_at[k] = static_cast<int>(step.size());
      step.push_back(sr.parameter_point(x[k]));
    }
    if (step.empty()) break;
    const std::filesystem::path f = folder / fmt::format("step{}", m);
    sr.run(step, f, fmt::format("{}, refit step {}", what, m));
    for (std::size_t k = 0; k < n; ++k) {
      if (step_at[k] < 0) continue;
      Eigen::VectorXd g;
      if (rs.shift_on(sr.features_at(f, step_at[k], nullptr, 0.0), rows[k], g))
        (void)fits[k]->take(x[k], g);
      else
        stopped[k] = true;
    }
  }
  std::vector<double> level(n, kNaN);
  for (std::size_t k = 0; k < n; ++k)
    if (fits[k]) level[k] = fits[k]->level();
  return level;
}

/// The refit's rounds per level: a level within this fraction of the one asked for is it.
constexpr double kRefitTolerance = 0.1;
constexpr int kRefitRounds = 3;

/// With truth.refit, each strength from the linear levels is tried and refitted, and moved by
/// s k / L (within ×4, the range and where the model builds) up to kRefitRounds times, until its
/// level after the refit is within kRefitTolerance of k: the level k, else the last one tried,
/// marked clamped, at its measured level.
void refit_strengths(const ScaleRuns& sr, const RowScale& rs, const std::filesystem::path& folder,
                     std::vector<EffectScale>& scales) {
  const BlindTest& b = sr.b;
  const std::size_t n = sr.truths.size();
  for (std::size_t l = 0; l < b.levels.size(); ++l) {
    const double k = b.levels[l];
    std::vector<double> s(n);
    std::vector<bool> open(n, true);
    for (std::size_t i = 0; i < n; ++i) {
      s[i] = scales[i].strength[l];
      scales[i].tried.emplace_back(), scales[i].refitted.emplace_back();
    }
    for (int round = 0; round < kRefitRounds; ++round) {
      if (std::none_of(open.begin(), open.end(), [](bool o) { return o; })) break;
      std::vector<double> run_s(n, kNaN);
      for (std::size_t i = 0; i < n; ++i)
        if (open[i]) run_s[i] = s[i];
      const std::vector<double> level =
          refitted_levels(sr, rs, run_s, folder / fmt::format("refit{}_{}", l, round),
                          fmt::format("truth at {:g} SD, round {}", k, round + 1));
      for (std::size_t i = 0; i < n; ++i) {
        if (!open[i]) continue;
        EffectScale& sc = scales[i];
        const EffectInfo* e = sr.truths[i];
        sc.tried[l].push_back(s[i]), sc.refitted[l].push_back(level[i]);
        sc.strength[l] = s[i], sc.level[l] = level[i];
        if (sr.control.on_stage)
          sr.control.on_stage(
              fmt::format("  {} at {:.4g}: {:.2f} SD after the refit", e->name, s[i], level[i]),
              -1);
        if (std::abs(level[i] / k - 1.0) <= kRefitTolerance) {
          sc.level[l] = k, sc.clamped[l] = false, open[i] = false;
          continue;
        }
        sc.clamped[l] = true;
        const double ratio = level[i] > 0 ? k / level[i] : 4.0;
        double next = std::min(s[i] * std::clamp(ratio, 0.25, 4.0), 0.9 * e->highest);
        next = buildable(b, sr.t, sr.library, e, next);
        if (round + 1 == kRefitRounds || next == s[i])
          open[i] = false;
        else
          s[i] = next;
      }
    }
  }
}

}  // namespace

/// Each truth effect's strength at each level: the nominal truth model's change at the
/// effect's reference strength against the null specimens' scatter gives the strength per SD
/// (linear); one run at that strength per level corrects it for the effect's curvature,
/// s = s_lin k / L(s_lin); with truth.refit, refit_strengths from there. Writes the null
/// specimens as the calibration dataset.
std::vector<EffectScale> effect_scales(const BlindTest& b, const TruthModel& t,
                                       const material::Library& library,
                                       const std::filesystem::path& folder,
                                       const DiagnosisControl& control) {
  const ScaleRuns sr(b, t, library, control);
  const std::vector<const EffectInfo*>& truths = sr.truths;
  const int n_cases = sr.n_cases;
  const std::uint64_t scale_seed = mix(b.seed, 0x5ca1eULL);
  const Evaluator& ev = sr.ev;

  // The nominal model, each truth at its reference strength, the null specimens.
  std::vector<std::vector<std::vector<std::string>>> points{{{}}};
  std::vector<double> reference;
  for (const EffectInfo* e : truths)
    reference.push_back(e->reference);
  const std::vector<int> at_reference = sr.effect_points(reference, points);
  // Each absorbed parameter one step up (the diagnosis' own steps): the truth's sensitivities.
  const int first_parameter = static_cast<int>(points.size());
  const auto n_absorb = static_cast<Eigen::Index>(t.d.absorb.size());
  std::vector<double> log_steps;
  for (Eigen::Index j = 0; j < n_absorb; ++j) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n_absorb);
    log_steps.push_back(std::log1p(t.d.absorb[static_cast<std::size_t>(j)].step));
    x(j) = log_steps.back();
    points.push_back(sr.parameter_point(x));
  }
  const int first_specimen = static_cast<int>(points.size());
  const int n_null = kCalibrationFactor * b.truth.specimens;
  for (int i = 0; i < n_null; ++i) {
    std::vector<std::vector<std::string>> per_case;
    for (int c = 0; c < n_cases; ++c)
      per_case.push_back(specimen_overrides(b, t, specimen_of(b, t, scale_seed, c, i)));
    points.push_back(per_case);
  }
  const std::filesystem::path scale_folder = folder / "scales";
  (void)ev.run(point_study(t.d, points), scale_folder, control, "truth scales");
  write_dataset(b, t, folder / "calibration", "calibration", n_null, scale_seed, 0.0,
                [&](int i, int c) { return ev.run_folder(scale_folder, first_specimen + i, c); });

  RowScale rs;
  rs.features = compared_features(b);
  rs.base = sr.features_at(scale_folder, 0, nullptr, 0.0);
  for (int c = 0; c < n_cases; ++c) {
    FeatureValues sd;
    sd.fill(kNaN);
    std::vector<FeatureValues> reps;
    for (int i = 0; i < n_null; ++i) {
      const Specimen sp = specimen_of(b, t, scale_seed, c, i);
      reps.push_back(
          run_features(ev.run_folder(scale_folder, first_specimen + i, c), b, t, c, 0.0, &sp));
    }
    for (const int f : rs.features) {
      std::vector<double> v;
      for (const FeatureValues& r : reps)
        if (std::isfinite(r[static_cast<std::size_t>(f)]))
          v.push_back(r[static_cast<std::size_t>(f)]);
      if (v.size() >= 2) sd[static_cast<std::size_t>(f)] = stats(v).sd;
    }
    rs.sd.push_back(sd);
  }
  for (Eigen::Index j = 0; j < n_absorb; ++j) {
    std::vector<FeatureValues> column =
        sr.features_at(scale_folder, first_parameter + static_cast<int>(j), nullptr, 0.0);
    for (int c = 0; c < n_cases; ++c)
      for (std::size_t f = 0; f < column[static_cast<std::size_t>(c)].size(); ++f) {
        const auto cc = static_cast<std::size_t>(c);
        column[cc][f] = (column[cc][f] - rs.base[cc][f]) / rs.sd[cc][f] /
                        log_steps[static_cast<std::size_t>(j)];
      }
    rs.jac.push_back(column);
  }
  rs.log_steps = log_steps;
  std::vector<EffectScale> scales;
  for (std::size_t k = 0; k < truths.size(); ++k) {
    EffectScale sc;
    sc.effect = truths[k]->name;
    const double level = rs.level(
        t, sr.features_at(scale_folder, at_reference[k], truths[k], reference[k]), &sc.row);
    if (!(level > 0))
      throw std::runtime_error(fmt::format(
          "blind test {}: truth effect {} changes no compared feature of the truth model in "
          "these load cases beyond what recalibrating the base parameters absorbs, so no "
          "strength gives it a level in SDs: leave it out, or add a load case that tells it "
          "from the base parameters",
          b.name, sc.effect));
    sc.per_sd = reference[k] / level;
    scales.push_back(sc);
  }

  // One run per truth and level at the linear strength, and the correction.
  for (std::size_t l = 0; l < b.levels.size(); ++l) {
    std::vector<double> linear;
    for (std::size_t k = 0; k < truths.size(); ++k)
      linear.push_back(
          buildable(b, t, library, truths[k],
                    std::min(b.levels[l] * scales[k].per_sd, 0.9 * truths[k]->highest)));
    std::vector<std::vector<std::vector<std::string>>> pts{{{}}};
    const std::vector<int> at = sr.effect_points(linear, pts);
    const std::filesystem::path f = folder / fmt::format("level{}", l);
    (void)ev.run(point_study(t.d, pts), f, control, fmt::format("truth at {:g} SD", b.levels[l]));
    for (std::size_t k = 0; k < truths.size(); ++k) {
      EffectScale& sc = scales[k];
      const double reached = rs.level(t, sr.features_at(f, at[k], truths[k], linear[k]), nullptr);
      // The correction at most ×4 either way, within the range and where the model builds.
      const double ratio = reached > 0 ? b.levels[l] / reached : 4.0;
      double strength = linear[k] * std::clamp(ratio, 0.25, 4.0);
      bool clamped = ratio < 0.25 || ratio > 4.0 || strength > 0.9 * truths[k]->highest;
      if (clamped) strength = 0.9 * truths[k]->highest;
      if (const double ok = buildable(b, t, library, truths[k], strength); ok != strength)
        strength = ok, clamped = true;
      sc.linear.push_back(linear[k]), sc.reached.push_back(reached);
      sc.strength.push_back(strength), sc.clamped.push_back(clamped);
      // A clamped strength's level: the correction's power law read backwards.
      sc.level.push_back(clamped ? reached * strength / linear[k] : b.levels[l]);
    }
  }
  if (b.truth.refit > 0) refit_strengths(sr, rs, folder, scales);
  return scales;
}

}  // namespace stalk::diagnose::truth_detail
