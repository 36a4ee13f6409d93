#include "diagnose/recalibrate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "diagnose/attribution.h"
#include "diagnose/trust_region.h"

namespace stalk::diagnose {
namespace {

constexpr int kShrinks = 3;           ///< radius cuts of one step before it gives up
constexpr double kStartRadius = 2.0;  ///< Δ of the first step, scaled coordinates
constexpr double kMaxRadius = 4.0;
constexpr double kFloor = 1.0;  ///< least singular value kept (trust_region.h)

/// The overrides of every load case at (x, s).
std::vector<std::vector<std::string>> point_overrides(const Evaluator& ev, int effect,
                                                      const Eigen::VectorXd& x, double s) {
  std::vector<std::vector<std::string>> out;
  for (int c = 0; c < ev.n_cases(); ++c) {
    std::vector<std::string> o = ev.parameters(c, x);
    if (effect >= 0) {
      std::string why;
      if (auto with = ev.effect(c, effect, s, o, why)) o = *with;
    }
    out.push_back(o);
  }
  return out;
}

/// A point run: its study, records and folder (a curve transform's column is read from them).
struct RunPoint {
  study::Study study;
  std::vector<study::RunRecord> records;
  std::filesystem::path dir;
};

/// The linear model at a point: the standardised residual and sensitivities, scaled.
struct Linearisation {
  Eigen::VectorXd r;
  Eigen::MatrixXd a;
};

}  // namespace

ModelGap recalibrate(const Evaluator& ev, const RecalibrationStart& start, const ModelGap& base,
                     const std::filesystem::path& folder, const DiagnosisControl& control) {
  const Diagnosis& d = ev.diagnosis();
  const int n_p = static_cast<int>(d.absorb.size());
  const EffectInfo* info =
      start.effect >= 0 ? d.effects[static_cast<std::size_t>(start.effect)] : nullptr;
  const bool transform = info != nullptr && info->kind == EffectKind::curve_transform;

  // The variables: the active parameters (column index j), then the strength (index n_p).
  std::vector<int> columns;
  std::vector<double> scale;
  for (int j = 0; j < n_p; ++j)
    if (start.active[static_cast<std::size_t>(j)])
      columns.push_back(j), scale.push_back(kParameterHalfRange);
  if (info != nullptr)
    columns.push_back(n_p), scale.push_back(0.5 * (info->highest - info->lowest));
  const auto n_v = static_cast<Eigen::Index>(columns.size());
  const Eigen::Index effect_column = info != nullptr ? n_v - 1 : -1;

  // The start (the base model, or the recalibrated one with the effect at 0) stands until a
  // point run beats it (best_iteration −1: none did).
  const ModelGap& origin = start.from != nullptr ? *start.from : base;
  ModelGap best = origin;
  best.label = start.label, best.effect = start.effect, best.strength = 0.0;
  best.parameters = start.parameters, best.best_iteration = -1;
  best.start = !start.at_model.empty() ? start.at_model
               : start.from != nullptr ? origin.label
                                       : "base";
  best.chi2_history.clear();
  if (best.parameters_log.size() != n_p) best.parameters_log = Eigen::VectorXd::Zero(n_p);
  finish_gap(best, &base);
  Eigen::VectorXd best_x = best.parameters_log;
  double best_s = 0.0;
  RunPoint best_point;

  // The start's linear model (RecalibrationStart): r, and A of J's active columns and S_e,
  // scaled.
  Linearisation lin;
  lin.r = start.residual;
  if (static_cast<std::size_t>(lin.r.size()) != fitted_rows(origin.rows).size() ||
      origin.n != base.n || start.jacobian.rows() != lin.r.size() || start.jacobian.cols() != n_p)
    throw std::logic_error("recalibrate: the linear model's rows are not the start's");
  lin.a = Eigen::MatrixXd::Zero(lin.r.size(), n_v);
  const bool has_signature = start.signature.size() == lin.r.size() && start.signature.allFinite();
  for (Eigen::Index k = 0; k < n_v; ++k)
    if (columns[static_cast<std::size_t>(k)] < n_p)
      lin.a.col(k) = start.jacobian.col(columns[static_cast<std::size_t>(k)]) *
                     scale[static_cast<std::size_t>(k)];
    else if (has_signature)
      lin.a.col(k) = start.signature * scale[static_cast<std::size_t>(k)];
  const bool no_estimate = info != nullptr && !has_signature;
  // The latest sensitivities run, per ln p, not whitened (ModelGap::jacobian).
  Eigen::MatrixXd jacobian;

  // The point x_best + scale·δ, every ln p within ±ln 3 and s within its range.
  const auto point_of = [&](const Eigen::VectorXd& delta, Eigen::VectorXd& x, double& s) {
    x = best_x, s = best_s;
    for (Eigen::Index k = 0; k < n_v; ++k) {
      const double v = delta(k) * scale[static_cast<std::size_t>(k)];
      if (k == effect_column)
        s += v;
      else
        x(columns[static_cast<std::size_t>(k)]) = std::clamp(
            x(columns[static_cast<std::size_t>(k)]) + v, -kParameterHalfRange, kParameterHalfRange);
    }
  };

  std::vector<double> history;
  // Runs the model at (x, s) in every load case into folder/name.
  const auto run_at = [&](const Eigen::VectorXd& x, double s, const std::string& name,
                          const std::string& message, RunPoint& p) {
    const std::vector<std::vector<std::string>> overrides = point_overrides(ev, start.effect, x, s);
    p.study = point_study(d, {overrides});
    p.dir = folder / name;
    p.records = ev.run(p.study, p.dir, control, message);
    ModelGap g;
    g.label = start.label, g.effect = start.effect, g.strength = s, g.start = best.start;
    g.parameters = start.parameters;
    g.overrides = overrides;
    g.parameters_log = x;
    g.rows = ev.rows(ev.values(p.study, p.records, p.dir, 0, transform ? s : 0.0));
    for (int c = 0; c < ev.n_cases(); ++c)
      g.runs.push_back(ev.run_folder(p.dir, 0, c));
    finish_gap(g, &base);
    history.push_back(g.chi2);
    return g;
  };
  // A point that lost rows (a run without a value) is no fit, however small its χ².
  const auto whole = [&](const ModelGap& g) {
    return g.n == base.n && g.n_held_out == base.n_held_out;
  };
  // The sensitivities at the best point (step<step>_sensitivities) and its linear model; false
  // when it has no calibration rows.
  const auto linearise = [&](int step) {
    const std::vector<int> which = fitted_rows(best.rows);
    if (which.empty()) return false;
    std::vector<std::vector<std::vector<std::string>>> points;
    std::vector<double> steps(static_cast<std::size_t>(n_v), 0.0);
    for (Eigen::Index k = 0; k < n_v; ++k) {
      const int j = columns[static_cast<std::size_t>(k)];
      if (j < n_p) {
        Eigen::VectorXd xj = best_x;
        steps[static_cast<std::size_t>(k)] = std::log1p(d.absorb[static_cast<std::size_t>(j)].step);
        xj(j) += steps[static_cast<std::size_t>(k)];
        points.push_back(point_overrides(ev, start.effect, xj, best_s));
        continue;
      }
      // Up by s_e, or down as far as the range allows when s_e up leaves it.
      const double up = std::min(info->reference, info->highest - best_s);
      const double down = std::min(info->reference, best_s - info->lowest);
      const double h = up >= 0.5 * info->reference || up >= down ? up : -down;
      if (std::abs(h) <= 1e-6 * info->reference) continue;
      steps[static_cast<std::size_t>(k)] = h;
      if (!transform) points.push_back(point_overrides(ev, start.effect, best_x, best_s + h));
    }
    RunPoint sens;
    if (!points.empty()) {
      sens.study = point_study(d, points);
      sens.dir = folder / fmt::format("step{}_sensitivities", step);
      sens.records = ev.run(sens.study, sens.dir, control,
                            fmt::format("{} (sensitivities at step {})", start.label, step));
    }
    const std::vector<std::size_t> q = quantity_indices(best.rows, ev.n_cases());
    const double compliance = transform ? best_s : 0.0;
    const Eigen::MatrixXd white = whitening(best.rows, which);
    jacobian = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(which.size()), n_p);
    lin.r = white * standardised_residual(best.rows, which);
    lin.a = Eigen::MatrixXd::Zero(lin.r.size(), n_v);
    int point = 0;
    for (Eigen::Index k = 0; k < n_v; ++k) {
      const double h = steps[static_cast<std::size_t>(k)];
      if (h == 0.0) continue;
      // A curve transform is differenced on the best point's run, both sides from curve.csv.
      Eigen::VectorXd col =
          k == effect_column && transform
              ? standardised_difference(best.rows, which, q,
                                        ev.values(best_point.study, best_point.records,
                                                  best_point.dir, 0, best_s + h, true),
                                        ev.values(best_point.study, best_point.records,
                                                  best_point.dir, 0, best_s, true),
                                        h)
              : standardised_change(
                    best.rows, which, q,
                    ev.values(sens.study, sens.records, sens.dir, point++, compliance), h);
      for (Eigen::Index i = 0; i < col.size(); ++i)
        if (!std::isfinite(col(i))) col(i) = 0.0;
      lin.a.col(k) = white * col * scale[static_cast<std::size_t>(k)];
      if (k != effect_column) jacobian.col(columns[static_cast<std::size_t>(k)]) = col;
    }
    return true;
  };

  double radius = kStartRadius;
  int step = 0, retry = 0, last = d.iterations;
  bool stepping = true;
  if (start.at.size() > 0) {
    // A given point: run first (step0) and stepped from however it compares with the model it
    // came from, then iterations + 1 solved steps; a point that lost rows is not stepped from.
    if (start.at.size() != n_p || start.effect >= 0)
      throw std::logic_error("recalibrate: a start point is one of the base parameters alone");
    RunPoint p;
    ModelGap g = run_at(start.at, 0.0, "step0", fmt::format("{} (its start)", start.label), p);
    stepping = whole(g);
    if (stepping) {
      best = g, best.best_iteration = 0, best_x = start.at, best_point = p;
      stepping = linearise(0);
    }
    step = 1, last = d.iterations + 1;
  }
  while (stepping) {
    Eigen::VectorXd delta = trust_region_step(lin.a, lin.r, radius, kFloor).delta;
    Eigen::VectorXd x;
    double s = 0.0;
    point_of(delta, x, s);
    if (info != nullptr && (s < info->lowest || s > info->highest)) {
      // The strength at its bound, and the parameters solved again with it fixed there.
      const double bound = std::clamp(s, info->lowest, info->highest);
      const double de = (bound - best_s) / scale.back();
      const Eigen::VectorXd rest =
          trust_region_step(lin.a.leftCols(n_v - 1), lin.r - lin.a.col(effect_column) * de, radius,
                            kFloor)
              .delta;
      delta.head(n_v - 1) = rest;
      delta(effect_column) = de;
      point_of(delta, x, s);
      s = bound;
    }
    if (step == 0 && no_estimate) s = start.strength;
    // The step as run (after the parameters' clamps) and the χ² it was predicted to reach.
    for (Eigen::Index k = 0; k < n_v; ++k)
      delta(k) = (k == effect_column ? s - best_s
                                     : x(columns[static_cast<std::size_t>(k)]) -
                                           best_x(columns[static_cast<std::size_t>(k)])) /
                 scale[static_cast<std::size_t>(k)];
    if (delta.norm() == 0.0) break;  // nothing left to step
    const double predicted = (lin.r - lin.a * delta).squaredNorm();

    const std::string name =
        retry > 0 ? fmt::format("step{}_retry{}", step, retry) : fmt::format("step{}", step);
    RunPoint p;
    ModelGap g =
        run_at(x, s, name,
               retry > 0 ? fmt::format("{} (step {}, radius cut {}×)", start.label, step, retry)
                         : fmt::format("{} (step {})", start.label, step),
               p);
    if (!(whole(g) && g.chi2 < best.chi2)) {
      if (retry == kShrinks) break;
      ++retry, radius = 0.25 * delta.norm();
      continue;
    }
    const double drop = lin.r.squaredNorm() - predicted;
    const double rho = drop > 0 ? (best.chi2 - g.chi2) / drop : 0.0;
    if (rho > 0.75 && delta.norm() > 0.9 * radius)
      radius = std::min(2.0 * radius, kMaxRadius);
    else if (rho < 0.25)
      radius = 0.5 * delta.norm();
    best = g, best.best_iteration = step, best_x = x, best_s = s, best_point = p;
    retry = 0;
    if (step >= last || !linearise(step)) break;
    ++step;
  }
  best.chi2_history = history;
  best.jacobian = jacobian;
  return best;
}

}  // namespace stalk::diagnose
