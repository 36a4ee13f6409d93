#include "diagnose/recalibrate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "diagnose/attribution.h"

namespace stalk::diagnose {
namespace {

constexpr int kLastRetries = 2;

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

}  // namespace

ModelGap recalibrate(const Evaluator& ev, const RecalibrationStart& start, const ModelGap& base,
                     const std::filesystem::path& folder, const DiagnosisControl& control) {
  const Diagnosis& d = ev.diagnosis();
  const int n_p = static_cast<int>(d.absorb.size());
  const EffectInfo* info =
      start.effect >= 0 ? d.effects[static_cast<std::size_t>(start.effect)] : nullptr;
  const bool transform = info != nullptr && info->kind == EffectKind::curve_transform;
  Eigen::VectorXd x = start.x;
  double s = start.strength;
  // The base model stands until a point run beats it (best_iteration −1: none did).
  ModelGap best = base;
  best.label = start.label, best.effect = start.effect, best.strength = 0.0;
  best.parameters = start.parameters, best.best_iteration = -1;
  best.parameters_log = Eigen::VectorXd::Zero(n_p);
  finish_gap(best, &base);
  Eigen::VectorXd best_x = Eigen::VectorXd::Zero(n_p);
  double best_s = 0.0;
  std::vector<double> history;
  int retries = 0;  // of the last iteration's point
  for (int it = 0; it <= d.iterations; ++it) {
    const bool last = it == d.iterations;
    // Point 0: the model at (x, s); then one point per active parameter and the effect's.
    std::vector<std::vector<std::vector<std::string>>> points{
        point_overrides(ev, start.effect, x, s)};
    std::vector<int> columns;  // parameter index, or n_p for the effect
    std::vector<double> steps;
    if (!last) {
      for (int j = 0; j < n_p; ++j) {
        if (!start.active[static_cast<std::size_t>(j)]) continue;
        Eigen::VectorXd xj = x;
        const double h = std::log1p(d.absorb[static_cast<std::size_t>(j)].step);
        xj(j) += h;
        points.push_back(point_overrides(ev, start.effect, xj, s));
        columns.push_back(j), steps.push_back(h);
      }
      if (info != nullptr) {
        // Up by s_e, or down as far as the range allows when s_e up leaves it.
        const double up = std::min(info->reference, info->highest - s);
        const double down = std::min(info->reference, s - info->lowest);
        const double h = up >= 0.5 * info->reference || up >= down ? up : -down;
        if (std::abs(h) > 1e-6 * info->reference) {
          if (!transform) points.push_back(point_overrides(ev, start.effect, x, s + h));
          columns.push_back(n_p), steps.push_back(h);
        }
      }
    }
    const study::Study st = point_study(d, points);
    const std::string name = retries > 0 ? fmt::format("iteration{}_retry{}", it, retries)
                                         : fmt::format("iteration{}", it);
    const std::filesystem::path dir = folder / name;
    const auto records = ev.run(
        st, dir, control,
        retries > 0 ? fmt::format("{} (iteration {}, step halved {}×)", start.label, it, retries)
                    : fmt::format("{} (iteration {})", start.label, it));
    const double compliance = transform ? s : 0.0;
    ModelGap g;
    g.label = start.label, g.effect = start.effect, g.strength = s;
    g.parameters = start.parameters;
    g.overrides = points.front(), g.parameters_log = x;
    g.rows = ev.rows(ev.values(st, records, dir, 0, compliance));
    for (int c = 0; c < ev.n_cases(); ++c)
      g.runs.push_back(ev.run_folder(dir, 0, c));
    finish_gap(g, &base);
    history.push_back(g.chi2);
    // A point that lost rows (a run without a value) is no fit, however small its χ².
    const bool whole = g.n == base.n && g.n_held_out == base.n_held_out;
    const bool improved = whole && g.chi2 < best.chi2;
    if (improved) best = g, best.best_iteration = it, best_x = x, best_s = s;
    const auto halve_back = [&] {  // the next point half way back to the best
      x = best_x + 0.5 * (x - best_x), s = best_s + 0.5 * (s - best_s);
    };
    // The last step needs no sensitivities: a point that does not beat the best is halved
    // back towards it, one run per load case each time, up to kLastRetries times.
    if (last && !improved && retries < kLastRetries) {
      ++retries, --it;
      halve_back();
      continue;
    }
    if (last) break;
    if (!improved) {
      halve_back();
      continue;
    }

    // The Gauss–Newton step at this point.
    std::vector<int> which;
    for (std::size_t i = 0; i < g.rows.size(); ++i)
      if (!g.rows[i].held_out && std::isfinite(g.rows[i].z)) which.push_back(static_cast<int>(i));
    if (which.empty()) break;
    const std::vector<std::size_t> q = quantity_indices(g.rows, ev.n_cases());
    Eigen::VectorXd r(static_cast<Eigen::Index>(which.size()));
    for (std::size_t i = 0; i < which.size(); ++i) {
      const GapRow& row = g.rows[static_cast<std::size_t>(which[i])];
      r(static_cast<Eigen::Index>(i)) = (row.measured - row.simulated) / row.se;
    }
    Eigen::MatrixXd a(r.size(), static_cast<Eigen::Index>(columns.size()));
    int point = 1;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const bool effect_column = columns[k] == n_p;
      // A curve transform is differenced on the same run, both sides read from curve.csv.
      Eigen::VectorXd col =
          effect_column && transform
              ? standardised_difference(g.rows, which, q,
                                        ev.values(st, records, dir, 0, s + steps[k], true),
                                        ev.values(st, records, dir, 0, s, true), steps[k])
              : standardised_change(g.rows, which, q,
                                    ev.values(st, records, dir, point++, compliance), steps[k]);
      for (Eigen::Index i = 0; i < col.size(); ++i)
        if (!std::isfinite(col(i))) col(i) = 0.0;
      a.col(static_cast<Eigen::Index>(k)) = col;
    }
    int rank = 0;
    const Eigen::VectorXd delta = pseudo_inverse(a, rank) * r;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const double dk = delta(static_cast<Eigen::Index>(k));
      if (columns[k] == n_p)
        s = std::clamp(s + dk, info->lowest, info->highest);
      else
        x(columns[k]) = std::clamp(x(columns[k]) + dk, -std::log(3.0), std::log(3.0));
    }
  }
  best.chi2_history = history;
  return best;
}

}  // namespace stalk::diagnose
