#include "diagnose/report.h"

#include <cmath>

#include <fmt/format.h>

#include "diagnose/charts.h"
#include "io/atomic_file.h"
#include "loadcase/curve_file.h"

namespace stalk::diagnose {
namespace {

nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

/// A value in the report's unit: N, mm, N/mm, mJ, MPa.
std::string shown(double v, const std::string& unit) {
  if (!std::isfinite(v)) return "—";
  if (unit == "m") return fmt::format("{:.4g} mm", 1e3 * v);
  if (unit == "N/m") return fmt::format("{:.4g} N/mm", 1e-3 * v);
  if (unit == "J") return fmt::format("{:.4g} mJ", 1e3 * v);
  if (unit == "Pa") return fmt::format("{:.4g} MPa", 1e-6 * v);
  return unit.empty() ? fmt::format("{:.4g}", v) : fmt::format("{:.4g} {}", v, unit);
}

std::string fixed(double v, const char* spec = "{:.2f}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : "—";
}

std::string pct(double v) {
  return std::isfinite(v) ? fmt::format("{:+.1f} %", 100 * v) : "—";
}

nlohmann::json row_json(const GapRow& r) {
  return {{"load_case", r.case_name},
          {"quantity", r.name},
          {"phase", r.phase},
          {"unit", r.unit},
          {"held_out", r.held_out},
          {"measured", num(r.measured)},
          {"measured_sd", num(r.measured_sd)},
          {"n", r.n},
          {"sd_assumed", r.sd_assumed},
          {"simulated", num(r.simulated)},
          {"simulated_sd", num(r.simulated_sd)},
          {"n_simulated", r.n_simulated},
          {"resolution_sd", num(std::abs(r.resolution_shift))},
          {"resolution_shift", num(r.resolution_shift)},
          {"se", num(r.se)},
          {"dof", num(r.dof)},
          {"relative_error", num(r.relative_error)},
          {"z", num(r.z)},
          {"p", num(r.p)},
          {"controlled", num(r.controlled)},
          {"flagged", r.flagged}};
}

nlohmann::json starts_json(const std::vector<StartRun>& starts) {
  nlohmann::json out = nlohmann::json::array();
  for (const StartRun& r : starts)
    out.push_back({{"start", r.start},
                   {"chi2", num(r.chi2)},
                   {"chi2_t", num(r.chi2_t)},
                   {"best_iteration", r.best_iteration}});
  return out;
}

nlohmann::json model_json(const ModelGap& g) {
  nlohmann::json rows = nlohmann::json::array();
  for (const GapRow& r : g.rows)
    rows.push_back(row_json(r));
  return {{"label", g.label},
          {"strength", num(g.strength)},
          {"parameters", g.parameters},
          {"overrides", g.overrides},
          {"chi2", num(g.chi2)},
          {"n", g.n},
          {"chi2_held_out", num(g.chi2_held_out)},
          {"n_held_out", g.n_held_out},
          {"chi2_t", num(g.chi2_t)},
          {"chi2_t_held_out", num(g.chi2_t_held_out)},
          {"aicc", num(g.aicc)},
          {"bic", num(g.bic)},
          {"closure", num(g.closure)},
          {"closure_held_out", num(g.closure_held_out)},
          {"start", g.start},
          {"starts", starts_json(g.starts)},
          {"chi2_history", g.chi2_history},
          {"best_iteration", g.best_iteration},
          {"rows", rows}};
}

std::string gap_table(const std::vector<GapRow>& rows, bool controlled, const std::string& q) {
  std::string t = fmt::format(
      "| load case | phase | quantity | measured (mean ± SD, n) | simulated | error | z |{}\n"
      "|---|---|---|---|---|---|---|{}\n",
      controlled ? " " + q + " | |" : "", controlled ? "---|---|" : "");
  for (const GapRow& r : rows) {
    const std::string sd = std::isfinite(r.measured_sd)
                               ? " ± " + shown(r.measured_sd, r.unit) + (r.sd_assumed ? "*" : "")
                               : " (no SD)";
    const std::string resolution =
        r.resolution_shift != 0 ? " ± " + shown(std::abs(r.resolution_shift), r.unit) + "†" : "";
    t +=
        fmt::format("| {}{} | {} | {} | {}{}, {} | {}{} | {} | {} |", r.case_name,
                    r.held_out ? " (held out)" : "", r.phase, r.name, shown(r.measured, r.unit), sd,
                    r.n, shown(r.simulated, r.unit), resolution, pct(r.relative_error), fixed(r.z));
    if (controlled)
      t += fmt::format(" {} | {} |", fixed(r.controlled, "{:.3g}"), r.flagged ? "**gap**" : "");
    t += "\n";
  }
  return t;
}

}  // namespace

std::string verdict_line(const Diagnosis& /*d*/, const DiagnosisResult& res) {
  return res.held_out.empty() ? res.verdict_text : res.verdict_text + "; " + res.held_out;
}

std::string attribution_line(const Diagnosis& d, const DiagnosisResult& res) {
  const Attribution& a = res.attribution;
  if (a.verdict == "consistent")
    return fmt::format(
        "consistent: recalibrating the base parameters brings the gap within the "
        "noise (chi2 {:.1f} -> {:.1f}, n {})",
        a.chi2_base, a.chi2_recalibrated, a.n);
  if (a.best >= 0) {
    const EffectScore& s = a.scores[static_cast<std::size_t>(a.best)];
    return fmt::format(
        "{} by {} (strength {:.3g} ± {:.2g}, delta chi2 {:.1f} of {:.1f} left "
        "after recalibration)",
        a.verdict, d.effects[static_cast<std::size_t>(a.best)]->name, s.strength, s.strength_se,
        s.delta_chi2, a.chi2_recalibrated);
  }
  return fmt::format(
      "unexplained: no candidate effect removes more of the gap than noise "
      "would (chi2 {:.1f} after recalibration, n {})",
      a.chi2_recalibrated, a.n);
}

nlohmann::json to_json(const Diagnosis& d, const DiagnosisResult& res) {
  const Attribution& a = res.attribution;
  nlohmann::json effects = nlohmann::json::array();
  for (std::size_t e = 0; e < a.scores.size(); ++e) {
    const EffectScore& s = a.scores[e];
    effects.push_back({{"effect", d.effects[e]->name},
                       {"applies", s.applies},
                       {"note", res.effect_notes[e]},
                       {"strength", num(s.strength)},
                       {"strength_se", num(s.strength_se)},
                       {"delta_chi2", num(s.delta_chi2)},
                       {"p", num(s.p)},
                       {"p_adjusted", num(s.p_adjusted)},
                       {"match", num(s.match)},
                       {"identifiability", num(s.identifiability)},
                       {"significant", s.significant},
                       {"at_bound", s.at_bound}});
  }
  nlohmann::json ranking = nlohmann::json::array();
  for (const int e : a.ranking)
    ranking.push_back(d.effects[static_cast<std::size_t>(e)]->name);
  nlohmann::json confusion = nlohmann::json::array();
  for (int x = 0; x < a.confusion.rows(); ++x) {
    nlohmann::json row = nlohmann::json::array();
    for (int y = 0; y < a.confusion.cols(); ++y)
      row.push_back(a.confusion(x, y));
    confusion.push_back(row);
  }
  nlohmann::json base_step = nlohmann::json::object();
  for (std::size_t j = 0; j < res.absorb_labels.size(); ++j)
    base_step[res.absorb_labels[j]] =
        a.base_step.size() > static_cast<int>(j) ? a.base_step(static_cast<int>(j)) : 0.0;
  // The linear model itself, for scripts: each attribution row's label, its standardised
  // residual r, and its rows of J (per ln p) and of the signatures (per unit strength; with
  // signature_strengths, the tangents S and the curvatures B, per unit strength squared).
  const auto row_of = [](const Eigen::MatrixXd& m, Eigen::Index i) {
    return std::vector<double>(m.row(i).begin(), m.row(i).end());
  };
  nlohmann::json linear = nlohmann::json::array();
  for (Eigen::Index k = 0; k < a.residual.size(); ++k) {
    const GapRow& row =
        res.base.rows[static_cast<std::size_t>(res.attribution_rows[static_cast<std::size_t>(k)])];
    linear.push_back({{"case", row.case_name},
                      {"feature", row.name},
                      {"residual", num(a.residual(k))},
                      {"jacobian", row_of(a.jacobian, k)},
                      {"signatures", row_of(a.signatures, k)}});
    if (a.curvature.size() > 0) linear.back()["curvature"] = row_of(a.curvature, k);
  }
  nlohmann::json confirmed = nlohmann::json::array();
  for (const ModelGap& g : res.confirmed)
    confirmed.push_back(model_json(g));
  return {{"tool", "stalkdem"},
          {"diagnosis", d.name},
          {"dataset", d.dataset.name},
          {"verdict", res.verdict},
          {"linear_verdict", a.verdict},
          {"held_out", res.held_out},
          {"named_effect",
           res.named >= 0 ? nlohmann::json(d.effects[static_cast<std::size_t>(res.named)]->name)
                          : nlohmann::json()},
          {"where", model_json(res.base)},
          {"resolution", d.resolution},
          {"resolution_covariance",
           d.resolution_covariance == ResolutionCovariance::diagonal ? "diagonal" : "rank_one"},
          {"breaks", res.breaks},
          {"which",
           {{"n", a.n},
            {"rank", a.rank},
            {"singular_values",
             std::vector<double>(a.singular_values.data(),
                                 a.singular_values.data() + a.singular_values.size())},
            {"chi2_base", a.chi2_base},
            {"chi2_recalibrated", a.chi2_recalibrated},
            {"p_recalibrated", a.p_recalibrated},
            {"base_step_log", base_step},
            {"effects", effects},
            {"ranking", ranking},
            {"confusion", confusion},
            {"absorb", res.absorb_labels},
            {"rows", linear}}},
          {"how_far", confirmed},
          {"notes", res.notes}};
}

std::vector<std::string> write_report(const Diagnosis& d, const DiagnosisResult& res,
                                      const std::filesystem::path& out,
                                      const std::string& gnuplot) {
  std::vector<std::string> warnings;
  const std::filesystem::path fig = out / "figures";
  std::filesystem::create_directories(fig);
  const Attribution& a = res.attribution;
  const std::string q = d.control == Control::holm ? "Holm p" : "BH q";
  std::string md = fmt::format("# Diagnosis {}\n\n", d.name);
  if (!d.description.empty()) md += d.description + "\n\n";
  md +=
      fmt::format("Dataset `{}` ({}), {} load cases, α = {}. **Verdict: {}.**\n\n", d.dataset.name,
                  d.dataset.folder.string(), d.cases.size(), d.alpha, verdict_line(d, res));

  // 1. Where.
  md += "## 1. Where the model disagrees\n\n";
  md += fmt::format(
      "The base model against the measurements: z = (simulated − measured)/SE, SE = √(s²/n + "
      "s_model²/n_model{}); {} over the {} rows with a z (flag: < {}). * an SD assumed as "
      "{} of the mean.{}\n\n",
      d.resolution != 0 ? " + s_d²" : "",
      d.control == Control::holm ? "Holm's family-wise control"
                                 : "Benjamini–Hochberg false-"
                                   "discovery control",
      std::count_if(res.base.rows.begin(), res.base.rows.end(),
                    [](const GapRow& r) { return std::isfinite(r.z); }),
      d.alpha, d.assumed_cv,
      d.resolution != 0
          ? fmt::format(" † the resolution SD s_d: of the base model's change with its "
                        "particles × {:g}, the part recalibration cannot take up (the whole "
                        "change in a held-out row), a known term of the SE.{}",
                        d.resolution,
                        d.resolution_covariance == ResolutionCovariance::rank_one
                            ? " The rows' shifts are one direction: every χ² below discounts "
                              "only the part of the gap along it (covariance diag(SE⁰²) + d dᵀ)."
                            : "")
          : "");
  md += gap_table(res.base.rows, true, q) + "\n";
  for (const DiagnosisCase& c : d.cases) {
    const DatasetCase& data = *d.dataset.find(c.data);
    for (const Measured& m : data.measured)
      if (!m.missing_ids.empty() &&
          std::find(c.quantities.begin(), c.quantities.end(), m.name) != c.quantities.end())
        md += fmt::format(
            "- {}: {} is absent in {} of {} replicates ({}): its mean is over the "
            "others.\n",
            c.data, m.name, m.missing_ids.size(), data.specimens.size(),
            fmt::join(m.missing_ids, ", "));
  }
  HeatMap h;
  h.title = "gap of the base model (z)";
  for (const DiagnosisCase& c : d.cases)
    h.rows.push_back(c.data);
  for (const GapRow& r : res.base.rows)
    if (std::find(h.columns.begin(), h.columns.end(), r.name) == h.columns.end())
      h.columns.push_back(r.name);
  h.z.assign(h.rows.size(), std::vector<double>(h.columns.size(), std::nan("")));
  for (const GapRow& r : res.base.rows)
    h.z[static_cast<std::size_t>(r.load_case)][static_cast<std::size_t>(
        std::find(h.columns.begin(), h.columns.end(), r.name) - h.columns.begin())] = r.z;
  const auto drawn = [&](const io::PlotOutcome& o, const std::string& name,
                         const std::string& alt) {
    if (!o.is_drawn) {
      warnings.push_back(o.warning);
      return std::string("(figure " + name + " not drawn: " + o.warning + ")\n\n");
    }
    return fmt::format("![{}](figures/{}.png)\n\n", alt, name);
  };
  md += "\n" + drawn(draw_heatmap(fig, "gap_heatmap", h, gnuplot), "gap_heatmap",
                     "z of every load case and quantity");
  for (std::size_t c = 0; c < d.cases.size(); ++c) {
    const DatasetCase& data = *d.dataset.find(d.cases[c].data);
    if (data.specimens.empty()) continue;
    CurveOverlay o;
    o.title = fmt::format("{}: {} replicates and the model", data.name, data.specimens.size());
    for (const SpecimenRecord& s : data.specimens)
      o.replicate_d.push_back(s.displacement), o.replicate_f.push_back(s.force);
    std::vector<const ModelGap*> models{&res.base};
    for (const ModelGap& g : res.confirmed)
      models.push_back(&g);
    for (const ModelGap* g : models) {
      std::vector<double> dd, ff;
      if (c < g->runs.size() && loadcase::read_curve_file(g->runs[c], dd, ff)) {
        if (g->effect >= 0 &&
            d.effects[static_cast<std::size_t>(g->effect)]->kind == EffectKind::curve_transform) {
          std::vector<double> d2, f2;
          compliant_curve(dd, ff, g->strength * kComplianceUnit, d2, f2);
          // The machine stops where the run stopped (its stop displacement), as evaluated.
          while (d2.size() > 2 && d2.back() > dd.back())
            d2.pop_back(), f2.pop_back();
          dd = d2, ff = f2;
        }
        o.model_labels.push_back(g->label), o.model_d.push_back(dd), o.model_f.push_back(ff);
      }
    }
    const std::string name = "curves_" + data.name;
    md += drawn(draw_overlay(fig, name, o, gnuplot), name, o.title);
  }
  md +=
      "Where bonds broke in the base model:\n\n| load case | broken | by family | by mode | "
      "along the axis (10 bins) |\n|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < d.cases.size(); ++c) {
    const nlohmann::json& b = res.breaks[c];
    int total = 0;
    std::string fam;
    const nlohmann::json by_family = b.value("by_family", nlohmann::json::object());
    for (auto it = by_family.begin(); it != by_family.end(); ++it)
      fam += fmt::format("{}{} {}", fam.empty() ? "" : ", ", it.key(), it.value().get<int>()),
          total += it.value().get<int>();
    std::string mode, axial;
    const nlohmann::json by_mode = b.value("by_mode", nlohmann::json::object());
    for (auto it = by_mode.begin(); it != by_mode.end(); ++it)
      mode += fmt::format("{}{} {}", mode.empty() ? "" : ", ", it.key(), it.value().get<int>());
    if (b.contains("axial") && b["axial"].contains("counts"))
      for (const auto& v : b["axial"]["counts"])
        axial += fmt::format("{}{}", axial.empty() ? "" : " ", v.get<int>());
    md += fmt::format("| {} | {} | {} | {} | {} |\n", d.cases[c].data, total,
                      fam.empty() ? "none" : fam, mode, axial);
  }

  // 2. Which.
  md += "\n## 2. Which effect explains it\n\n";
  md += fmt::format(
      "Over the {} rows of the calibration load cases with a z: χ² = {:.2f} for the base "
      "model; recalibrating the {} base parameters ({}; rank {}, the singular values of J ln 3 "
      "of at least 1 among {:.3g}) could bring it to {:.2f} "
      "(ν = {}, p = {:.3g}) in the linear model of the signatures{}, whose ranking below picks "
      "the effects §3 recalibrates with. Its verdict: {}.\n\n",
      a.n, a.chi2_base, res.absorb_labels.size(), fmt::join(res.absorb_labels, ", "), a.rank,
      fmt::join(a.singular_values.data(), a.singular_values.data() + a.singular_values.size(),
                ", "),
      a.chi2_recalibrated, a.n - a.rank, a.p_recalibrated,
      a.curvature.size() > 0
          ? fmt::format(" (each effect's a quadratic in its strength through its runs at {} × "
                        "its reference, the strength fitted along it)",
                        fmt::join(d.signature_strengths, ", "))
          : "",
      attribution_line(d, res));
  md +=
      "| rank | effect | strength ± SE | Δχ² | p (Bonferroni) | match | identifiability | "
      "significant |\n|---|---|---|---|---|---|---|---|\n";
  int rank = 0;
  for (const int e : a.ranking) {
    const EffectScore& s = a.scores[static_cast<std::size_t>(e)];
    md += fmt::format("| {} | {} | {:.3g} ± {:.2g}{} | {:.2f} | {:.3g} | {:+.2f} | {:.2f} | {} |\n",
                      ++rank, d.effects[static_cast<std::size_t>(e)]->name, s.strength,
                      s.strength_se, s.at_bound ? " (at its bound)" : "", s.delta_chi2,
                      s.p_adjusted, s.match, s.identifiability, s.significant ? "yes" : "no");
  }
  for (std::size_t e = 0; e < a.scores.size(); ++e)
    if (!a.scores[e].applies)
      md += fmt::format(
          "| — | {} | does not apply: {} | | | | | |\n", d.effects[e]->name,
          res.effect_notes[e].empty() ? "its signature is absorbed or zero" : res.effect_notes[e]);
  md +=
      "\nHow confusable the effects are for these tests (|cos| of their signatures once "
      "recalibration is removed; 1: indistinguishable):\n\n|  |";
  std::string sep = "|---|";
  for (const int e : a.ranking)
    md += fmt::format(" {} |", d.effects[static_cast<std::size_t>(e)]->name), sep += "---|";
  md += "\n" + sep + "\n";
  for (const int x : a.ranking) {
    md += fmt::format("| {} |", d.effects[static_cast<std::size_t>(x)]->name);
    for (const int y : a.ranking)
      md += fmt::format(" {:.2f} |", a.confusion(x, y));
    md += "\n";
  }

  // 3. How far.
  md += "\n## 3. How far the gap closes\n\n";
  md += fmt::format(
      "Each model recalibrated and run, not predicted: the base parameters alone, then with "
      "each top effect and its strength, by trust-region Gauss–Newton from the linear model of "
      "§2 ({} further steps, the sensitivities run again at each best point); the best point "
      "run is kept. An effect model is recalibrated from the recalibrated model (the effect "
      "at 0) and from the base, and the lower χ²_t kept; the base parameters alone are then "
      "recalibrated again from each effect model's best point (the effect removed), and the "
      "lowest χ²_t kept. Closure = (χ²_base − χ²)/(χ²_base − n), "
      "the share of the gap above the replicate-scatter floor. χ²_t sums the rows' normal scores "
      "(z for Student's t with the replicates' degrees of freedom{}): the verdict's tests take "
      "it.\n\n",
      d.iterations,
      d.resolution != 0 && d.resolution_covariance == ResolutionCovariance::rank_one
          ? "; χ² and χ²_t of the whitened rows, theory §23.2"
          : "");
  md +=
      "| model | k | χ² (n) | χ²_t | AICc | BIC | closure | held-out χ² (n) | held-out closure |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  std::vector<const ModelGap*> all{&res.base};
  for (const ModelGap& g : res.confirmed)
    all.push_back(&g);
  for (const ModelGap* g : all)
    md += fmt::format(
        "| {} | {} | {:.2f} ({}) | {:.2f} | {} | {} | {} | {} | {} |\n", g->label, g->parameters,
        g->chi2, g->n, g->chi2_t, fixed(g->aicc), fixed(g->bic),
        g == &res.base ? "" : pct(g->closure),
        g->n_held_out ? fmt::format("{:.2f} ({})", g->chi2_held_out, g->n_held_out) : "—",
        g == &res.base || !g->n_held_out ? "" : pct(g->closure_held_out));
  for (const ModelGap& g : res.confirmed) {
    md += fmt::format(
        "\n### {}\n\nFrom the {} model. χ² at each point run, the retries of a step included: "
        "{:.2f} (the best: step {}; −1: none beat the model it started from){}.\n\n",
        g.label, g.start, fmt::join(g.chi2_history, ", "), g.best_iteration,
        g.effect >= 0 ? fmt::format("; strength {:.4g}", g.strength) : "");
    if (g.starts.size() > 1) {
      std::vector<std::string> others;
      for (std::size_t k = 1; k < g.starts.size(); ++k)
        others.push_back(fmt::format("from the {} model χ²_t {:.2f} (χ² {:.2f})", g.starts[k].start,
                                     g.starts[k].chi2_t, g.starts[k].chi2));
      md += fmt::format(
          "Recalibrated from {} starts, the lowest χ²_t kept: from the {} model χ²_t {:.2f} "
          "(χ² {:.2f}; kept), {}.\n\n",
          g.starts.size(), g.starts[0].start, g.starts[0].chi2_t, g.starts[0].chi2,
          fmt::join(others, ", "));
    }
    for (std::size_t c = 0; c < g.overrides.size(); ++c)
      md += fmt::format("- {}: `{}`\n", d.cases[c].data, fmt::join(g.overrides[c], "`, `"));
    md += "\n" + gap_table(g.rows, false, q);
  }
  if (!res.notes.empty()) {
    md += "\n## Notes\n\n";
    for (const std::string& n : res.notes)
      md += "- " + n + "\n";
  }
  io::write_atomic(out / "report.md", md);
  io::write_atomic(out / "diagnosis.json", to_json(d, res).dump(2) + "\n");
  return warnings;
}

}  // namespace stalk::diagnose
