// The truth datasets of a blind test (blind.h, docs/theory.md §24): the truth model, its
// strengths per replicate SD, the sealed labels and the datasets.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "base/sha256.h"
#include "base/splitmix.h"
#include "diagnose/attribution.h"
#include "diagnose/blind.h"
#include "diagnose/evaluate.h"
#include "diagnose/refit.h"
#include "io/atomic_file.h"
#include "loadcase/curve_file.h"

namespace stalk::diagnose {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The null calibration set has this many times a dataset's specimens: the base model's
/// calibration and the replicate SDs of the levels both come from it.
constexpr int kCalibrationFactor = 2;

/// splitmix64 of a golden-ratio combination of a and b: independent seeds for every dataset,
/// load case and specimen.
std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  return base::splitmix64(a * 0x9e3779b97f4a7c15ULL + b +
                          (0x632be59bd9b4e019ULL - 0x9e3779b97f4a7c15ULL));
}

/// U(0, 1) from the top 53 bits, and N(0, 1) by Box–Muller: the same numbers on every
/// platform (the standard distributions are implementation-defined).
double uniform(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * 0x1.0p-53;
}
double normal(std::mt19937_64& g) {
  const double u = std::max(uniform(g), 1e-300), v = uniform(g);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
}

/// The bond parameters a specimen's own stiffness and strength scale.
constexpr const char* kStiffnessKeys[] = {"specimen.bonds.normal_stiffness",
                                          "specimen.bonds.shear_stiffness"};
constexpr const char* kStrengthKeys[] = {"specimen.bonds.critical_normal_stress",
                                         "specimen.bonds.critical_shear_stress"};

/// The truth model: the diagnosis' base model with the truth's overrides, one run per point.
struct TruthModel {
  Diagnosis d;
  std::vector<double> diameter;  ///< per load case, D₀ (m)
  std::vector<double> stop;      ///< per load case, the machine's stop displacement (m, 0: none)
  std::vector<double> bow;       ///< per load case, e₀ (m; read only with truth.bow_sd > 0)
  /// Per load case, the value and SI unit of each of kStiffnessKeys then kStrengthKeys.
  std::vector<std::vector<std::pair<double, std::string>>> bonds;
  /// The mean moisture content over the calibration load cases' specimens (NaN: none given).
  double reference_moisture = kNaN;
};

TruthModel truth_model(const BlindTest& b, const material::Library& library) {
  TruthModel t;
  t.d = truth_diagnosis(b);
  t.d.workers = b.workers;
  const study::Study one = point_study(t.d, {{{}}});
  study::check_runs(one, library);
  for (std::size_t c = 0; c < t.d.cases.size(); ++c) {
    const int ci = static_cast<int>(c);
    std::string unit;
    t.diameter.push_back(base_value(t.d, ci, "specimen.outline.diameter", {}, unit));
    t.stop.push_back(study::read_run(one, one.runs[c], library).stop.displacement);
    if (b.truth.bow_sd > 0) t.bow.push_back(base_value(t.d, ci, kBowKey, {}, unit));
    t.bonds.emplace_back();
    for (const auto* keys : {kStiffnessKeys, kStrengthKeys})
      for (int k = 0; k < 2; ++k)
        if ((keys == kStiffnessKeys ? b.truth.stiffness_cv : b.truth.strength_cv) > 0) {
          const double v = base_value(t.d, ci, keys[k], {}, unit);
          t.bonds.back().emplace_back(v, unit);
        } else {
          t.bonds.back().emplace_back(0.0, "");
        }
  }
  double wet = 0.0;
  int n_wet = 0;
  for (std::size_t c = 0; c < b.truth.moisture.size(); ++c)
    if (!t.d.cases[c].held_out) wet += b.truth.moisture[c], ++n_wet;
  if (n_wet > 0) t.reference_moisture = wet / n_wet;
  return t;
}

/// One tested specimen of a dataset: its own diameter, bond stiffness and strength (a factor
/// on the model's), bond-stiffness scatter seed and seating toe, the seed of its noise, and
/// its own moisture and bow where the truth scatters them.
struct Specimen {
  int c = 0;
  double diameter = 0.0, toe = 0.0, stiffness = 1.0, strength = 1.0;
  double moisture = kNaN;  ///< wet basis (NaN: the truth gives none)
  double bow = kNaN;       ///< m (NaN: the model's)
  std::uint64_t scatter_seed = 0, noise_seed = 0;
};

Specimen specimen_of(const BlindTest& b, const TruthModel& t, std::uint64_t seed, int c, int i) {
  std::mt19937_64 g(mix(seed, static_cast<std::uint64_t>(1000 * c + i)));
  Specimen s;
  s.c = c;
  s.diameter = t.diameter[static_cast<std::size_t>(c)] * (1.0 + b.truth.diameter_cv * normal(g));
  s.toe = b.truth.toe * (0.5 + uniform(g));
  s.scatter_seed = g() % 1000000000ULL + 1;
  s.noise_seed = g();
  s.stiffness = std::max(0.2, 1.0 + b.truth.stiffness_cv * normal(g));
  s.strength = std::max(0.2, 1.0 + b.truth.strength_cv * normal(g));
  if (!b.truth.moisture.empty()) {
    const auto k = static_cast<std::size_t>(c);
    s.moisture = std::clamp(b.truth.moisture[k] + b.truth.moisture_sd[k] * normal(g), 0.0, 0.99);
  }
  if (b.truth.bow_sd > 0)  // drawn last: a truth without it keeps every other draw
    s.bow = specimen_bow(t.bow[static_cast<std::size_t>(c)], b.truth.bow_sd, normal(g));
  return s;
}

std::vector<std::string> specimen_overrides(const BlindTest& b, const TruthModel& t,
                                            const Specimen& s) {
  std::vector<std::string> o{fmt::format("specimen.outline.diameter={:.6f} mm", 1e3 * s.diameter)};
  if (std::isfinite(s.bow)) o.push_back(bow_override(s.bow));
  if (b.truth.stiffness_scatter > 0) {
    o.push_back(
        fmt::format("specimen.bonds.scatter.stiffness_range={}", b.truth.stiffness_scatter));
    o.push_back(fmt::format("specimen.bonds.scatter.seed={}", s.scatter_seed));
  }
  const auto& bonds = t.bonds[static_cast<std::size_t>(s.c)];
  for (int k = 0; k < 2; ++k) {
    if (b.truth.stiffness_cv > 0)
      o.push_back(fmt::format("{}={:.8g} {}", kStiffnessKeys[k],
                              bonds[static_cast<std::size_t>(k)].first * s.stiffness,
                              bonds[static_cast<std::size_t>(k)].second));
    if (b.truth.strength_cv > 0)
      o.push_back(fmt::format("{}={:.8g} {}", kStrengthKeys[k],
                              bonds[static_cast<std::size_t>(2 + k)].first * s.strength,
                              bonds[static_cast<std::size_t>(2 + k)].second));
  }
  return o;
}

/// The overrides of effect `e` at strength s on the truth model of load case c with `with`
/// (empty for a curve transform, or where it does not apply). The bonds follow `moisture`, the
/// specimen's own content, or else the load case's mean (the moisture effect).
std::vector<std::string> truth_effect(const BlindTest& b, const TruthModel& t,
                                      const material::Library& library, const EffectInfo* e,
                                      double s, int c, const std::vector<std::string>& with,
                                      double moisture = kNaN) {
  if (e == nullptr || e->kind == EffectKind::curve_transform || s == 0.0) return {};
  ResolvedBase rb = resolve_base(t.d, c, with, library);
  rb.base.spec = &rb.spec;
  rb.base.moisture = kNaN, rb.base.reference_moisture = t.reference_moisture;
  if (!b.truth.moisture.empty())
    rb.base.moisture =
        std::isfinite(moisture) ? moisture : b.truth.moisture[static_cast<std::size_t>(c)];
  std::string why;
  const auto o = effect_overrides(*e, s, rb.base, why);
  return o.value_or(std::vector<std::string>{});
}

/// Whether the truth model of every load case builds with effect e at strength s, for the
/// nominal specimen and for one 3 SDs thinner than it (the bow's bounds do not depend on the
/// diameter: read_blind_test checks the most bowed specimen).
bool builds(const BlindTest& b, const TruthModel& t, const material::Library& library,
            const EffectInfo* e, double s) {
  for (const double scale : {1.0, 1.0 - 3.0 * b.truth.diameter_cv}) {
    std::vector<std::vector<std::string>> per_case;
    for (int c = 0; c < static_cast<int>(t.d.cases.size()); ++c) {
      std::vector<std::string> with{
          fmt::format("specimen.outline.diameter={:.6f} mm",
                      1e3 * scale * t.diameter[static_cast<std::size_t>(c)])};
      const std::vector<std::string> o = truth_effect(b, t, library, e, s, c, with);
      with.insert(with.end(), o.begin(), o.end());
      per_case.push_back(with);
    }
    try {
      study::check_runs(point_study(t.d, {per_case}), library);
    } catch (const base::InputError&) {
      return false;
    }
  }
  return true;
}

/// s, or the nearest strength the truth model builds with: up by × 1.5 (a Weibull scatter below
/// a CV of 1.3 % has a modulus above the schema's 100), then down by ÷ 1.5 (a taper that leaves
/// no room for the wall's rings), within 0.9 of the range.
double buildable(const BlindTest& b, const TruthModel& t, const material::Library& library,
                 const EffectInfo* e, double s) {
  if (builds(b, t, library, e, s)) return s;
  for (double up = s; up < 0.9 * e->highest;) {
    up = std::min(1.5 * up, 0.9 * e->highest);
    if (builds(b, t, library, e, up)) return up;
  }
  for (double down = s / 1.5; down > 1e-6 * s; down /= 1.5)
    if (builds(b, t, library, e, down)) return down;
  return s;
}

/// The features the diagnosis compares: its `features`, else every one.
std::vector<int> compared_features(const BlindTest& b) {
  std::vector<int> out;
  for (const std::string& name : b.model.features)
    if (const int f = feature_index(name); f >= 0) out.push_back(f);
  if (b.model.features.empty())
    for (int f = 0; f < n_features; ++f)
      out.push_back(f);
  return out;
}

/// Features of a run's recorded curve (NaN where the run left none).
FeatureValues run_features(const std::filesystem::path& dir, const BlindTest& b,
                           const TruthModel& t, int c, double compliance, const Specimen* s) {
  std::vector<double> disp, force, rd, rf;
  FeatureValues nan_values;
  nan_values.fill(kNaN);
  if (!loadcase::read_curve_file(dir, disp, force)) return nan_values;
  recorded_curve(disp, force, compliance, s ? s->toe : 0.0, b.truth.toe_force,
                 t.stop[static_cast<std::size_t>(c)], s ? b.truth.noise : 0.0,
                 s ? s->noise_seed : 0, rd, rf);
  if (rd.size() < 3) return nan_values;
  return curve_features(rd, rf, b.model.feature_options);
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  io::write_atomic(file, text);
}

/// Writes a dataset of the truth's runs: per load case, metadata.yaml and one recorded curve
/// per specimen (`run_dir(i, c)` the folder of specimen i's run in load case c).
void write_dataset(const BlindTest& b, const TruthModel& t, const std::filesystem::path& folder,
                   const std::string& name, int n_spec, std::uint64_t seed, double compliance,
                   const std::function<std::filesystem::path(int, int)>& run_dir) {
  std::filesystem::remove_all(folder);
  write_text(
      folder / "dataset.yaml",
      fmt::format("name: {}\ndescription: \"blind-test dataset {} of {}\"\n", name, name, b.name));
  for (std::size_t c = 0; c < t.d.cases.size(); ++c) {
    const DiagnosisCase& dc = t.d.cases[c];
    std::string meta = fmt::format(
        "test: {}\ndescription: \"{} specimens\"\ndisplacement_unit: mm\nforce_unit: "
        "N\nspecimens:\n",
        dc.test, n_spec);
    for (int i = 0; i < n_spec; ++i) {
      const Specimen sp = specimen_of(b, t, seed, static_cast<int>(c), i);
      std::vector<double> disp, force, rd, rf;
      const std::filesystem::path dir = run_dir(i, static_cast<int>(c));
      if (!loadcase::read_curve_file(dir, disp, force))
        throw std::runtime_error("the truth run in " + dir.string() + " left no curve");
      recorded_curve(disp, force, compliance, sp.toe, b.truth.toe_force, t.stop[c], b.truth.noise,
                     sp.noise_seed, rd, rf);
      write_text(folder / dc.data / fmt::format("S{}.csv", i + 1), curve_csv(rd, rf));
      const std::string wet =
          std::isfinite(sp.moisture) ? fmt::format(", moisture: {:.4f}", sp.moisture) : "";
      meta += fmt::format("  - {{id: S{0}, curve: S{0}.csv, diameter: {1:.3f} mm{2}}}\n", i + 1,
                          1e3 * sp.diameter, wet);
    }
    write_text(folder / dc.data / "metadata.yaml", meta);
  }
}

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
  const auto point = [&](const Eigen::VectorXd& x) {
    std::vector<std::vector<std::string>> per_case;
    for (int c = 0; c < sr.n_cases; ++c)
      per_case.push_back(sr.ev.parameters(c, x));
    return per_case;
  };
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
        sens.push_back(point(x));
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
      step.push_back(point(x[k]));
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
      std::vector<double> run_s(n, kNaN);
      for (std::size_t i = 0; i < n; ++i)
        if (open[i]) run_s[i] = s[i];
      if (std::none_of(open.begin(), open.end(), [](bool o) { return o; })) break;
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
    std::vector<std::vector<std::string>> per_case;
    for (int c = 0; c < n_cases; ++c)
      per_case.push_back(ev.parameters(c, x));
    points.push_back(per_case);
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

}  // namespace

Diagnosis truth_diagnosis(const BlindTest& b) {
  Diagnosis d = b.model;
  d.common.insert(d.common.end(), b.truth.set.begin(), b.truth.set.end());
  d.replicate_key.clear(), d.replicate_values.clear();
  d.resolution = 0.0;
  return d;
}

std::string bow_override(double e) {
  return fmt::format("{}={:.6f} mm", kBowKey, 1e3 * e);
}

double specimen_bow(double e0, double sd, double xi) {
  return std::min(std::abs(e0 + sd * xi), e0 + 3.0 * sd);
}

namespace {

nlohmann::json label_json(const TruthLabel& l) {
  return {{"id", l.id},       {"kind", l.kind},         {"effect", l.effect},
          {"level", l.level}, {"strength", l.strength}, {"clamped", l.clamped},
          {"seed", l.seed}};
}

/// The labels: every truth effect at every level, the outside ones, the nulls; shuffled by the
/// seed (Fisher–Yates on the generator's raw output) and numbered in that order.
std::vector<TruthLabel> make_labels(const BlindTest& b, const std::vector<EffectScale>& scales) {
  std::vector<TruthLabel> labels;
  std::vector<const EffectInfo*> truths = b.effects;
  truths.insert(truths.end(), b.outside.begin(), b.outside.end());
  for (std::size_t k = 0; k < truths.size(); ++k)
    for (std::size_t v = 0; v < b.levels.size(); ++v) {
      TruthLabel l;
      l.kind = k < b.effects.size() ? "effect" : "outside";
      l.effect = truths[k]->name;
      l.strength = scales[k].strength[v];
      l.clamped = scales[k].clamped[v];
      l.level = scales[k].level[v];
      labels.push_back(l);
    }
  for (int i = 0; i < b.nulls; ++i)
    labels.push_back({"", "null", "", 0.0, 0.0, false, 0});
  std::mt19937_64 g(mix(b.seed, 0x0bd3ULL));
  for (std::size_t i = labels.size(); i > 1; --i)
    std::swap(labels[i - 1], labels[g() % i]);
  const int width = labels.size() >= 100 ? 3 : 2;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    labels[i].id = fmt::format("D{:0{}}", i + 1, width);
    labels[i].seed = mix(b.seed, 0xd47aULL + i) % 1000000000ULL;
  }
  return labels;
}

const EffectInfo* truth_of(const TruthLabel& l) {
  return l.kind == "null" ? nullptr : find_effect(l.effect);
}

}  // namespace

void recorded_curve(const std::vector<double>& disp, const std::vector<double>& force,
                    double compliance, double toe, double toe_force, double stop, double noise,
                    std::uint64_t noise_seed, std::vector<double>& out_d,
                    std::vector<double>& out_f) {
  double peak = 0.0;
  for (const double f : force)
    peak = std::max(peak, f);
  const double f_t = std::max(toe_force * peak, 1e-12);
  series_curve(
      disp, force,
      [&](double f) { return compliance * f + toe * (1.0 - std::exp(-std::max(f, 0.0) / f_t)); },
      out_d, out_f);
  if (stop > 0)
    while (out_d.size() > 2 && out_d.back() > stop)
      out_d.pop_back(), out_f.pop_back();
  std::mt19937_64 g(noise_seed);
  if (noise > 0)
    for (double& f : out_f)
      f += noise * peak * normal(g);
}

std::string curve_csv(const std::vector<double>& displacement, const std::vector<double>& force) {
  std::string csv = "displacement,force\n";
  double last = -std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < displacement.size(); ++r) {
    const std::string d = fmt::format("{:.6f}", 1e3 * displacement[r]);
    if (const double mm = std::stod(d); mm > last) {
      csv += fmt::format("{},{:.6f}\n", d, force[r]);
      last = mm;
    }
  }
  return csv;
}

SealedSet make_truth_datasets(const BlindTest& b, const material::Library& library,
                              const std::filesystem::path& out, const DiagnosisControl& control) {
  const TruthModel t = truth_model(b, library);
  SealedSet sealed;
  sealed.scales = effect_scales(b, t, library, out / "truth", control);
  sealed.calibration = out / "truth" / "calibration";
  const std::vector<TruthLabel> labels = make_labels(b, sealed.scales);

  // The seal, before any dataset exists.
  nlohmann::json lj = nlohmann::json::array();
  for (const TruthLabel& l : labels)
    lj.push_back(label_json(l));
  const std::string text = lj.dump(1) + "\n";
  sealed.hash = base::sha256_hex(text);
  write_text(out / "labels.json", text);
  write_text(out / "labels.sha256", sealed.hash + "  labels.json\n");
  if (control.on_stage) control.on_stage("labels sealed, sha256 " + sealed.hash, -1);

  // A folder of an earlier, larger blind test keeps no dataset, diagnosis or oracle of its own.
  for (const char* stage : {"datasets", "diagnoses", "oracle"})
    if (std::filesystem::is_directory(out / stage))
      for (const auto& entry : std::filesystem::directory_iterator(out / stage))
        if (std::none_of(labels.begin(), labels.end(),
                         [&](const TruthLabel& l) { return entry.path().filename() == l.id; }))
          std::filesystem::remove_all(entry.path());

  // The truth runs: per dataset, per specimen, every load case.
  const int n_cases = static_cast<int>(t.d.cases.size());
  const int n_spec = b.truth.specimens;
  std::vector<std::vector<std::vector<std::string>>> points;
  for (const TruthLabel& l : labels)
    for (int i = 0; i < n_spec; ++i) {
      std::vector<std::vector<std::string>> per_case;
      for (int c = 0; c < n_cases; ++c) {
        const Specimen sp = specimen_of(b, t, l.seed, c, i);
        std::vector<std::string> o = specimen_overrides(b, t, sp);
        const std::vector<std::string> e =
            truth_effect(b, t, library, truth_of(l), l.strength, c, o, sp.moisture);
        o.insert(o.end(), e.begin(), e.end());
        per_case.push_back(o);
      }
      points.push_back(per_case);
    }
  const study::Study s = point_study(t.d, points);
  const Evaluator ev(t.d, library);
  const std::filesystem::path runs = out / "truth" / "runs";
  const auto records = ev.run(s, runs, control, "truth datasets");

  for (std::size_t k = 0; k < labels.size(); ++k) {
    const TruthLabel& l = labels[k];
    for (int i = 0; i < n_spec; ++i)
      for (int c = 0; c < n_cases; ++c) {
        const auto& rec = records[static_cast<std::size_t>((k * n_spec + i) * n_cases + c)];
        if (!is_usable(rec))
          throw std::runtime_error(fmt::format("truth run {} of dataset {} ({}) {}: {}", rec.index,
                                               l.id, t.d.cases[static_cast<std::size_t>(c)].data,
                                               rec.status, rec.error));
      }
    const EffectInfo* e = truth_of(l);
    const double compliance =
        e != nullptr && e->kind == EffectKind::curve_transform ? l.strength * kComplianceUnit : 0.0;
    write_dataset(
        b, t, out / "datasets" / l.id, l.id, n_spec, l.seed, compliance,
        [&](int i, int c) { return ev.run_folder(runs, static_cast<int>(k) * n_spec + i, c); });
    sealed.ids.push_back(l.id);
  }
  return sealed;
}

std::vector<TruthLabel> open_labels(const std::filesystem::path& out, const std::string& hash) {
  std::ifstream f(out / "labels.json", std::ios::binary);
  if (!f) throw std::runtime_error((out / "labels.json").string() + ": the sealed labels are gone");
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::ifstream seal(out / "labels.sha256");
  std::string sealed_hash;
  seal >> sealed_hash;
  if (base::sha256_hex(text) != hash || sealed_hash != hash)
    throw std::runtime_error(fmt::format(
        "{}: its sha256 (or labels.sha256) is not the {} sealed before the diagnoses ran: the "
        "labels have changed",
        (out / "labels.json").string(), hash));
  std::vector<TruthLabel> labels;
  for (const auto& j : nlohmann::json::parse(text))
    labels.push_back({j.at("id"), j.at("kind"), j.at("effect"), j.at("level"), j.at("strength"),
                      j.at("clamped"), j.at("seed")});
  return labels;
}

}  // namespace stalk::diagnose
