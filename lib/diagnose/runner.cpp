#include "diagnose/runner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "diagnose/evaluate.h"
#include "diagnose/recalibrate.h"
#include "loadcase/curve_file.h"

namespace stalk::diagnose {
namespace {

/// A recalibration from the base model's linear model (§23.3), with effect e (−1: none); the
/// effect's first strength is the attribution's estimate, or its reference where there is none.
RecalibrationStart start_at_base(const Diagnosis& d, const DiagnosisResult& res, int e) {
  const Attribution& a = res.attribution;
  RecalibrationStart st;
  st.effect = e, st.active = res.active, st.parameters = a.rank;
  st.jacobian = a.jacobian, st.residual = a.residual;
  if (e < 0) {
    st.label = "recalibrated";
    return st;
  }
  const EffectScore& s = a.scores[static_cast<std::size_t>(e)];
  const EffectInfo& info = *d.effects[static_cast<std::size_t>(e)];
  st.label = "recalibrated + " + std::string(info.name);
  st.parameters = a.rank + 1;
  if (s.applies && std::isfinite(s.strength))
    st.signature = secant(a.signatures, a.curvature, e, s.strength);
  else
    st.strength = info.reference;
  return st;
}

/// Effect e's recalibration from the recalibrated model `recal` (the effect at 0, §23.5), which
/// moved from the base: r there, its latest J (§23.3's where it ran none) and §23.3's S_e, all
/// whitened by its rows.
RecalibrationStart start_at_recalibrated(const Diagnosis& d, const DiagnosisResult& res, int e,
                                         const ModelGap& recal) {
  RecalibrationStart st = start_at_base(d, res, e);
  const std::vector<int> which = fitted_rows(recal.rows);
  const Eigen::MatrixXd white = whitening(recal.rows, which);
  st.from = &recal;
  st.residual = white * standardised_residual(recal.rows, which);
  st.jacobian = white * (recal.jacobian.size() > 0 ? recal.jacobian : res.base_jacobian);
  if (st.signature.size() > 0)
    st.signature = white * secant(res.base_signatures, res.base_curvature, e,
                                  res.attribution.scores[static_cast<std::size_t>(e)].strength);
  return st;
}

/// Of `runs`, the one with the lowest χ²_t (the first on a tie), with every run in its
/// `starts`, the kept one first.
ModelGap keep_lowest(std::vector<ModelGap> runs) {
  std::size_t kept = 0;
  for (std::size_t k = 1; k < runs.size(); ++k)
    if (runs[k].chi2_t < runs[kept].chi2_t) kept = k;
  std::vector<StartRun> starts{
      {runs[kept].start, runs[kept].chi2, runs[kept].chi2_t, runs[kept].best_iteration}};
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (k != kept)
      starts.push_back({runs[k].start, runs[k].chi2, runs[k].chi2_t, runs[k].best_iteration});
  ModelGap best = std::move(runs[kept]);
  best.starts = std::move(starts);
  return best;
}

/// Effect e recalibrated from both starts (§23.5): from `recal` into `folder`, from the base
/// into `from_base`; the lower χ²_t, the verdict's measure, is kept (the recalibrated start
/// on a tie), with both runs in its `starts`. Where recalibration kept the base model the two
/// starts are one.
ModelGap recalibrate_effect(const Evaluator& ev, const Diagnosis& d, const DiagnosisResult& res,
                            int e, const ModelGap& recal, const std::filesystem::path& folder,
                            const std::filesystem::path& from_base,
                            const DiagnosisControl& control) {
  if (recal.best_iteration < 0)
    return recalibrate(ev, start_at_base(d, res, e), res.base, folder, control);
  std::vector<ModelGap> runs;
  runs.push_back(
      recalibrate(ev, start_at_recalibrated(d, res, e, recal), res.base, folder, control));
  runs.push_back(recalibrate(ev, start_at_base(d, res, e), res.base, from_base, control));
  return keep_lowest(std::move(runs));
}

/// The recalibrated model (res.confirmed.front()) also recalibrated from each effect model's
/// best point with the effect removed (§23.5), into `folder`/model0_from_model<m>, where that
/// point is not the recalibrated model's own: an effect model may have found base parameters
/// that recalibration from the base did not reach, and the likelihood ratio is then the
/// effect's, not the better search's. The lowest χ²_t is kept (the start from the base on a
/// tie), with every run in its `starts`.
void recalibrate_from_effects(const Evaluator& ev, const Diagnosis& d, DiagnosisResult& res,
                              const std::filesystem::path& folder,
                              const DiagnosisControl& control) {
  std::vector<ModelGap> runs{res.confirmed.front()};
  std::vector<Eigen::VectorXd> points{runs.front().parameters_log};
  for (std::size_t m = 1; m < res.confirmed.size(); ++m) {
    const ModelGap& g = res.confirmed[m];
    // An effect model that kept its start (the base or the recalibrated model) found no point
    // of its own; nor does one whose point a run has started from.
    if (g.best_iteration < 0) continue;
    if (std::find(points.begin(), points.end(), g.parameters_log) != points.end()) continue;
    points.push_back(g.parameters_log);
    RecalibrationStart st = start_at_base(d, res, -1);
    st.at = g.parameters_log, st.at_model = g.label;
    ModelGap run =
        recalibrate(ev, st, res.base, folder / fmt::format("model0_from_model{}", m), control);
    // A start point that lost rows is no start (its result is the base model's copy).
    if (run.best_iteration >= 0) runs.push_back(std::move(run));
  }
  if (runs.size() > 1) res.confirmed.front() = keep_lowest(std::move(runs));
}

}  // namespace

ModelGap recalibrate_with(const Diagnosis& d, const material::Library& library,
                          const DiagnosisResult& res, int e, const std::filesystem::path& folder,
                          const DiagnosisControl& control) {
  if (res.confirmed.empty())
    throw std::logic_error("recalibrate_with: the diagnosis has no recalibrated model");
  Evaluator ev(d, library);
  ev.set_resolution(res.resolution_shift);
  return recalibrate_effect(ev, d, res, e, res.confirmed.front(), folder, folder / "from_base",
                            control);
}

DiagnosisResult run_diagnosis(const Diagnosis& d, const material::Library& library,
                              const std::filesystem::path& out, const DiagnosisControl& control) {
  DiagnosisResult res;
  Evaluator ev(d, library);
  const int n_cases = ev.n_cases();
  const int n_absorb = static_cast<int>(d.absorb.size());
  const int n_effects = static_cast<int>(d.effects.size());

  // Stage 1: the signature runs: the base model, each parameter at p (1 + h), each effect at
  // its reference strength (a curve transform needs no run).
  std::vector<std::vector<std::vector<std::string>>> points{{{}}};
  for (int j = 0; j < n_absorb; ++j) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n_absorb);
    x(j) = std::log1p(d.absorb[static_cast<std::size_t>(j)].step);
    std::vector<std::vector<std::string>> per_case;
    for (int c = 0; c < n_cases; ++c)
      per_case.push_back({ev.parameters(c, x)[static_cast<std::size_t>(j)]});
    points.push_back(per_case);
    res.absorb_labels.push_back(d.absorb[static_cast<std::size_t>(j)].label);
  }
  std::vector<int> effect_point(static_cast<std::size_t>(n_effects), -1);
  // Per effect and load case: whether its reference run there has the effect (not the base).
  std::vector<std::vector<bool>> built(static_cast<std::size_t>(n_effects),
                                       std::vector<bool>(static_cast<std::size_t>(n_cases)));
  res.effect_notes.assign(static_cast<std::size_t>(n_effects), "");
  for (int e = 0; e < n_effects; ++e) {
    const EffectInfo& info = *d.effects[static_cast<std::size_t>(e)];
    res.effect_names.push_back(info.name);
    if (info.kind == EffectKind::curve_transform) continue;
    std::vector<std::vector<std::string>> per_case;
    std::vector<std::string> missing;
    for (int c = 0; c < n_cases; ++c) {
      std::string why;
      const auto o = ev.effect(c, e, info.reference, {}, why);
      if (!o)
        missing.push_back(fmt::format("{}: {}", d.cases[static_cast<std::size_t>(c)].data, why));
      built[static_cast<std::size_t>(e)][static_cast<std::size_t>(c)] = o.has_value();
      per_case.push_back(o.value_or(std::vector<std::string>{}));
    }
    if (missing.size() == static_cast<std::size_t>(n_cases)) {
      res.effect_notes[static_cast<std::size_t>(e)] = fmt::format("{}", fmt::join(missing, "; "));
      continue;
    }
    for (const std::string& m : missing)
      res.notes.push_back(
          fmt::format("{} does not apply in {} (its signature there is 0)", info.name, m));
    effect_point[static_cast<std::size_t>(e)] = static_cast<int>(points.size());
    points.push_back(per_case);
  }
  // The resolution run: the base model with its particles × k.
  int resolution_point = -1;
  if (d.resolution != 0) {
    std::vector<std::vector<std::string>> per_case;
    for (int c = 0; c < n_cases; ++c)
      per_case.push_back(resolution_overrides(d, c, library));
    resolution_point = static_cast<int>(points.size());
    points.push_back(per_case);
  }
  // Each effect at its further signature strengths (§23.3), after every point above so that a
  // signature folder run at the reference alone is resumed: per effect, each further strength
  // with its point (−1 for a curve transform, which needs no run); a strength above the
  // effect's range, or not built where the reference run was, is left out with a note.
  const std::vector<double>& strengths = d.signature_strengths;
  std::vector<std::vector<std::pair<double, int>>> further(static_cast<std::size_t>(n_effects));
  for (std::size_t k = 1; k < strengths.size(); ++k)
    for (int e = 0; e < n_effects; ++e) {
      const EffectInfo& info = *d.effects[static_cast<std::size_t>(e)];
      const bool transform = info.kind == EffectKind::curve_transform;
      if (!transform && effect_point[static_cast<std::size_t>(e)] < 0) continue;
      const double s = strengths[k] * info.reference;
      if (s > info.highest) {
        res.notes.push_back(
            fmt::format("{} at {:g} × its reference is above its range ({:g}); its signature is "
                        "fitted without that strength",
                        info.name, strengths[k], info.highest));
        continue;
      }
      if (transform) {
        further[static_cast<std::size_t>(e)].emplace_back(s, -1);
        continue;
      }
      std::vector<std::vector<std::string>> per_case;
      std::string unbuilt;
      for (int c = 0; c < n_cases && unbuilt.empty(); ++c) {
        std::string why;
        const auto o = ev.effect(c, e, s, {}, why);
        if (!o && built[static_cast<std::size_t>(e)][static_cast<std::size_t>(c)])
          unbuilt = fmt::format("{}: {}", d.cases[static_cast<std::size_t>(c)].data, why);
        per_case.push_back(o.value_or(std::vector<std::string>{}));
      }
      if (!unbuilt.empty()) {
        res.notes.push_back(
            fmt::format("{} at {:g} × its reference cannot be built in {}; its signature is fitted "
                        "without that strength",
                        info.name, strengths[k], unbuilt));
        continue;
      }
      further[static_cast<std::size_t>(e)].emplace_back(s, static_cast<int>(points.size()));
      points.push_back(per_case);
    }
  const std::filesystem::path sig_folder = d.signatures.empty() ? out / "signatures" : d.signatures;
  const study::Study sig = point_study(d, points);
  const auto sig_records = ev.run(sig, sig_folder, control, "signatures");

  for (const study::RunRecord& rec : sig_records)
    if (rec.status == "diverged" && is_usable(rec))
      res.notes.push_back(fmt::format(
          "signature run {} ({}) diverged after {} bonds broke; its curve up to then is used: {}",
          rec.index, sig.runs[static_cast<std::size_t>(rec.index)].load_case,
          rec.summary.value("broken_bonds", 0), rec.error));
  // J, the absorbed parameters' sensitivities over the rows `which` of `rows` (§23.3); a run
  // without a value gives 0, with a note when `notes` is given.
  const auto absorbed_jacobian = [&](const std::vector<GapRow>& rows, const std::vector<int>& which,
                                     std::vector<std::string>* notes) {
    const std::vector<std::size_t> q = quantity_indices(rows, n_cases);
    Eigen::MatrixXd jac(static_cast<Eigen::Index>(which.size()), n_absorb);
    for (int j = 0; j < n_absorb; ++j) {
      const AbsorbParameter& a = d.absorb[static_cast<std::size_t>(j)];
      Eigen::VectorXd col = standardised_change(
          rows, which, q, ev.values(sig, sig_records, sig_folder, 1 + j, 0.0), std::log1p(a.step));
      for (Eigen::Index i = 0; i < col.size(); ++i)
        if (!std::isfinite(col(i))) {
          const GapRow& r = rows[static_cast<std::size_t>(which[static_cast<std::size_t>(i)])];
          if (notes != nullptr)
            notes->push_back(fmt::format(
                "the run of {} at +{:.0f} % gave no {} in {}: its sensitivity there is taken as 0",
                a.label, 100 * a.step, r.name, r.case_name));
          col(i) = 0.0;
        }
      jac.col(j) = col;
    }
    return jac;
  };

  // A point whose run in some load case gave no curve stops the diagnosis.
  const auto require_usable = [&](int point, const std::string& what) {
    for (int c = 0; c < n_cases; ++c)
      if (const auto& rec = sig_records[ev.first_run(point, c)]; !is_usable(rec))
        throw std::runtime_error(fmt::format("{} in load case {} {}: {}", what,
                                             d.cases[static_cast<std::size_t>(c)].load_case,
                                             rec.status, rec.error));
  };
  require_usable(0, "the base model's run");

  // The base model's gap, each row's SE with its resolution SD.
  const PointValues base_values = ev.values(sig, sig_records, sig_folder, 0, 0.0);
  if (resolution_point >= 0) {
    require_usable(resolution_point,
                   fmt::format("the resolution run (particles × {:g})", d.resolution));
    const std::vector<GapRow> plain = ev.rows(base_values);
    const std::vector<int> which = fitted_rows(plain), held = scored_rows(plain, true);
    res.resolution_shift =
        resolution_shift(d, plain, which, absorbed_jacobian(plain, which, nullptr), held,
                         absorbed_jacobian(plain, held, nullptr), base_values,
                         ev.values(sig, sig_records, sig_folder, resolution_point, 0.0), res.notes);
    ev.set_resolution(res.resolution_shift);
  }
  res.base.label = "base";
  res.base.rows = ev.rows(base_values);
  control_rows(res.base.rows, d.control, d.alpha);
  res.base.overrides.assign(static_cast<std::size_t>(n_cases), {});
  for (int c = 0; c < n_cases; ++c) {
    res.base.runs.push_back(ev.run_folder(sig_folder, 0, c));
    res.breaks.push_back(
        sig_records[ev.first_run(0, c)].summary.value("breaks", nlohmann::json::object()));
  }
  finish_gap(res.base, nullptr);

  // Stage 2: the linear attribution over the calibration load cases' rows, every vector in the
  // rows' whitened frame (the identity without joint resolution shifts).
  res.attribution_rows = fitted_rows(res.base.rows);
  const std::vector<int>& which = res.attribution_rows;
  const std::vector<std::size_t> q = quantity_indices(res.base.rows, n_cases);
  const auto n_rows = static_cast<Eigen::Index>(which.size());
  const Eigen::VectorXd resid = standardised_residual(res.base.rows, which);
  const Eigen::MatrixXd jac = absorbed_jacobian(res.base.rows, which, &res.notes);
  // Effect e's standardised change per unit strength at s, from its run `point`; a curve
  // transform is differenced against the base read the same way (from curve.csv).
  const auto effect_slope = [&](const EffectInfo& info, int point, double s) -> Eigen::VectorXd {
    if (info.kind == EffectKind::curve_transform)
      return standardised_difference(res.base.rows, which, q,
                                     ev.values(sig, sig_records, sig_folder, 0, s, true),
                                     ev.values(sig, sig_records, sig_folder, 0, 0.0, true), s);
    return standardised_change(res.base.rows, which, q,
                               ev.values(sig, sig_records, sig_folder, point, 0.0), s);
  };
  Eigen::MatrixXd sigm(n_rows, n_effects);
  std::vector<EffectRange> ranges(static_cast<std::size_t>(n_effects));
  for (int e = 0; e < n_effects; ++e) {
    const EffectInfo& info = *d.effects[static_cast<std::size_t>(e)];
    EffectRange& range = ranges[static_cast<std::size_t>(e)];
    range.lowest = info.lowest, range.highest = info.highest;
    const bool transform = info.kind == EffectKind::curve_transform;
    sigm.col(e).setZero();
    if (!transform && effect_point[static_cast<std::size_t>(e)] < 0) {
      range.applies = false;
      continue;
    }
    const Eigen::VectorXd col =
        effect_slope(info, effect_point[static_cast<std::size_t>(e)], info.reference);
    if (!col.allFinite()) {
      range.applies = false;
      for (Eigen::Index i = 0; i < col.size(); ++i)
        if (!std::isfinite(col(i)) && res.effect_notes[static_cast<std::size_t>(e)].empty()) {
          const GapRow& r =
              res.base.rows[static_cast<std::size_t>(which[static_cast<std::size_t>(i)])];
          res.effect_notes[static_cast<std::size_t>(e)] =
              fmt::format("its run gave no {} in {}", r.name, r.case_name);
        }
      continue;
    }
    sigm.col(e) = col;
  }
  // With further strengths, each effect's quadratic through them (S_e, B_e); the reference
  // run's S_e where a further run gave no value.
  Eigen::MatrixXd curv;
  if (strengths.size() > 1) {
    curv = Eigen::MatrixXd::Zero(n_rows, n_effects);
    for (int e = 0; e < n_effects; ++e) {
      const EffectInfo& info = *d.effects[static_cast<std::size_t>(e)];
      if (!ranges[static_cast<std::size_t>(e)].applies) continue;
      std::vector<double> at{info.reference};
      std::vector<Eigen::VectorXd> slopes{sigm.col(e)};
      for (const auto& [s, point] : further[static_cast<std::size_t>(e)]) {
        const Eigen::VectorXd col = effect_slope(info, point, s);
        if (!col.allFinite()) {
          res.notes.push_back(fmt::format(
              "{} at {:g} × its reference gave no value in some row: its signature is the "
              "reference run's alone",
              info.name, s / info.reference));
          at.resize(1), slopes.resize(1);
          break;
        }
        at.push_back(s), slopes.push_back(col);
      }
      Eigen::MatrixXd g(n_rows, static_cast<Eigen::Index>(slopes.size()));
      for (std::size_t k = 0; k < slopes.size(); ++k)
        g.col(static_cast<Eigen::Index>(k)) = slopes[k];
      Eigen::VectorXd tangent, bend;
      quadratic_signature(at, g, tangent, bend);
      sigm.col(e) = tangent, curv.col(e) = bend;
    }
  }
  const Eigen::MatrixXd white = whitening(res.base.rows, which);
  res.attribution = attribute(white * resid, white * jac, white * sigm, ranges, d.alpha,
                              curv.size() > 0 ? Eigen::MatrixXd(white * curv) : curv);
  res.base_jacobian = jac, res.base_signatures = sigm, res.base_curvature = curv;

  // Stage 3: recalibration alone, and with each top effect, run (recalibrate.h).
  res.active.assign(static_cast<std::size_t>(n_absorb), false);
  const double largest = jac.size() > 0 ? jac.colwise().norm().maxCoeff() : 0.0;
  for (int j = 0; j < n_absorb; ++j)
    res.active[static_cast<std::size_t>(j)] = jac.col(j).norm() > 1e-9 * largest && largest > 0;
  // The recalibrated model first, from the base; each effect model from it, the effect at 0,
  // so that it never ends above it (the nested model's own optimum), and from the base.
  std::vector<int> tried;
  for (const int e : res.attribution.ranking) {
    if (static_cast<int>(tried.size()) >= d.confirm_effects) break;
    if (!(res.attribution.scores[static_cast<std::size_t>(e)].delta_chi2 > 0)) break;
    tried.push_back(e);
  }
  res.confirmed.reserve(1 + tried.size());
  res.confirmed.push_back(recalibrate(ev, start_at_base(d, res, -1), res.base,
                                      out / "recalibrate" / "model0", control));
  for (std::size_t m = 0; m < tried.size(); ++m)
    res.confirmed.push_back(
        recalibrate_effect(ev, d, res, tried[m], res.confirmed.front(),
                           out / "recalibrate" / fmt::format("model{}", m + 1),
                           out / "recalibrate" / fmt::format("model{}_from_base", m + 1), control));
  recalibrate_from_effects(ev, d, res, out / "recalibrate", control);
  // The verdict on the models run: the recalibrated model against the noise, then the best
  // effect model against it by the likelihood ratio (Bonferroni over the effects that apply).
  {
    const Attribution& a = res.attribution;
    const double nu = a.n - a.rank;
    const ModelGap& recal = res.confirmed.front();
    const int n_apply = static_cast<int>(a.ranking.size());
    if (nu <= 0) {
      res.verdict = "undetermined";
      res.verdict_text = fmt::format(
          "undetermined: the {} base parameters can meet all {} rows (rank {}), so the data "
          "test nothing; give more quantities or load cases, or absorb fewer parameters",
          d.absorb.size(), a.n, a.rank);
    } else if (const double p0 = chi_square_tail(recal.chi2_t, nu); p0 >= d.alpha) {
      res.verdict = "consistent";
      res.verdict_text = fmt::format(
          "consistent: the recalibrated base model meets the calibration rows within their "
          "noise (χ²_t {:.2f} over {} rows, ν = {}, p = {:.2g}; the base model {:.2f})",
          recal.chi2_t, recal.n, nu, p0, res.base.chi2_t);
    } else {
      const ModelGap* best = nullptr;
      for (std::size_t m = 1; m < res.confirmed.size(); ++m)
        if (best == nullptr || res.confirmed[m].chi2_t < best->chi2_t) best = &res.confirmed[m];
      const double drop = best != nullptr ? recal.chi2_t - best->chi2_t : 0.0;
      const double p_drop = std::min(1.0, n_apply * chi_square_tail(drop, 1.0));
      if (best != nullptr && drop > 0 && p_drop < d.alpha) {
        res.named = best->effect;
        const double p1 = nu - 1 > 0 ? chi_square_tail(best->chi2_t, nu - 1) : 1.0;
        res.verdict = p1 >= d.alpha ? "explained" : "partly explained";
        res.verdict_text = fmt::format(
            "{} by {} at strength {:.3g}: recalibrated with it the model's χ²_t falls from {:.2f} "
            "to {:.2f} over {} rows (likelihood ratio p = {:.2g}, Bonferroni over {} effects); "
            "what is left is {}within the noise (p = {:.2g})",
            res.verdict, d.effects[static_cast<std::size_t>(best->effect)]->name, best->strength,
            recal.chi2_t, best->chi2_t, best->n, p_drop, n_apply, p1 >= d.alpha ? "" : "not ", p1);
      } else {
        res.verdict = "unexplained";
        res.verdict_text = fmt::format(
            "unexplained: the recalibrated model misses the calibration rows (χ²_t {:.2f} over {} "
            "rows, p = {:.2g}) and {}",
            recal.chi2_t, recal.n, p0,
            res.confirmed.size() > 1 ? "no effect tried removes significantly more"
                                     : "no effect was tried (confirm_effects: 0)");
      }
    }
  }
  // What the held-out load cases say of the recalibrated models.
  std::vector<std::string> held;
  for (const ModelGap& g : res.confirmed)
    if (g.n_held_out > 0) {
      const double p = chi_square_tail(g.chi2_t_held_out, g.n_held_out);
      held.push_back(
          fmt::format("{} {} (χ²_t {:.1f} over {} rows, p = {:.2g})", g.label,
                      p < d.alpha ? "disagrees with them" : "meets them within the noise",
                      g.chi2_t_held_out, g.n_held_out, p));
    }
  if (!held.empty()) res.held_out = fmt::format("held-out load cases: {}", fmt::join(held, "; "));
  return res;
}

}  // namespace stalk::diagnose
