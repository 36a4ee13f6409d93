#include "calibrate/report.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "calibrate/charts.h"
#include "calibrate/targets.h"
#include "io/atomic_file.h"

namespace stalk::calibrate {
namespace {

namespace fs = std::filesystem;

std::string g(double v, int digits = 5) {
  if (!std::isfinite(v)) return "—";
  return fmt::format("{:.{}g}", v, digits);
}

std::string pct(double v) {
  return std::isfinite(v) ? fmt::format("{:+.2f} %", 100 * v) : "—";
}

std::string p_text(double p) {
  if (!std::isfinite(p)) return "";
  return p < 1e-4 ? "< 0.0001" : fmt::format("{:.4f}", p);
}

std::string value_of(const CalFactor& f, double v) {
  return f.factor.unit.empty() ? g(v, 6) : g(v, 6) + " " + f.factor.unit;
}

std::vector<std::string> labels_of(const Calibration& cal, const std::vector<int>& which) {
  std::vector<std::string> out;
  for (const int j : which)
    out.push_back(cal.factors[static_cast<std::size_t>(j)].label);
  return out;
}

std::string method_name(doe::ScreenMethod m) {
  return m == doe::ScreenMethod::lenth ? "Lenth's pseudo standard error" : "t test of the fit";
}

/// A stage's runs: the point, its carried factors (actual), every response and J.
std::string points_table(const Calibration& cal, const StageResult& st, int highlight = -1) {
  std::string s = "| point |";
  for (const int j : st.factors)
    s += " " + cal.factors[static_cast<std::size_t>(j)].label + " |";
  for (const auto& r : cal.responses)
    s += " " + r.label + " |";
  s += " objective | status |\n|---|";
  for (std::size_t k = 0; k < st.factors.size() + cal.responses.size() + 2; ++k)
    s += "---|";
  s += "\n";
  for (int p = 0; p < st.n_points(); ++p) {
    const bool bold = p == highlight;
    s += bold ? fmt::format("| **{}** |", p) : fmt::format("| {} |", p);
    const study::Run& run = st.study.runs[static_cast<std::size_t>(
        p * static_cast<int>(st.study.load_cases.size()) *
        std::max<int>(1, static_cast<int>(st.study.replicate_values.size())))];
    for (std::size_t i = 0; i < st.factors.size(); ++i)
      s += " " + g(run.actual[i], 5) + " |";
    for (Eigen::Index r = 0; r < st.y.cols(); ++r)
      s += " " + g(st.y(p, r), 6) + " |";
    s += " " + g(st.objective[static_cast<std::size_t>(p)], 4) + " | " +
         (st.status[static_cast<std::size_t>(p)] == "finished"
              ? "finished"
              : "**" + st.status[static_cast<std::size_t>(p)] + "**") +
         " |\n";
  }
  return s;
}

/// The ANOVA of a fit, its term rows named by the factors' names.
std::string anova_table(const doe::SurfaceFit& fit, const std::vector<std::string>& names) {
  std::string s =
      "| source | sum of squares | df | mean square | F | p |\n|---|---|---|---|---|---|\n";
  for (const auto& row : fit.anova) {
    std::string source = row.source;
    for (const auto& t : fit.terms)
      if (t.degree() > 0 && doe::term_name(t) == row.source) source = doe::term_name(t, names);
    s += fmt::format("| {} | {} | {} | {} | {} | {} |\n", source, g(row.sum_of_squares, 5),
                     g(row.df, 3), g(row.mean_square, 5), g(row.f, 5), p_text(row.p));
  }
  return s;
}

std::string fit_statistics(const doe::SurfaceFit& fit) {
  return fmt::format(
      "R² = {}, adjusted R² = {}, predicted R² = {}, standard deviation {}, CV = {} %, "
      "{} residual degrees of freedom.\n",
      g(fit.r2, 4), g(fit.adjusted_r2, 4), g(fit.predicted_r2, 4), g(fit.std_dev, 4),
      g(fit.cv_percent, 3), g(fit.df_residual, 3));
}

/// Every carried factor's linear term ranked by its F (the paper's "influence").
std::vector<std::pair<std::string, double>> influence(const doe::SurfaceFit& fit,
                                                      const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t k = 0; k < fit.terms.size(); ++k)
    if (fit.terms[k].degree() == 1) {
      const std::string name = doe::term_name(fit.terms[k], names);
      for (const auto& row : fit.anova)
        if (row.source == doe::term_name(fit.terms[k])) out.emplace_back(name, row.f);
    }
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.second > b.second; });
  return out;
}

std::string response_stem(const Calibration& cal, std::size_t r) {
  const Response& resp = cal.responses[r];
  std::string s = file_stem(cal.load_cases[static_cast<std::size_t>(resp.load_case)].name) + "_";
  s += resp.result.empty() ? fmt::format("curve{}_station{}", resp.curve + 1, resp.station + 1)
                           : resp.result;
  for (char& ch : s)
    if (ch == '.') ch = '_';
  return s;
}

/// The reduced first-order model of the screening: the carried factors only.
doe::SurfaceFit reduced_fit(const CalibrationResult& res, int k_all, Eigen::Index r) {
  std::vector<doe::Term> terms = {doe::Term{std::vector<int>(static_cast<std::size_t>(k_all), 0)}};
  for (const int j : res.kept) {
    doe::Term t{std::vector<int>(static_cast<std::size_t>(k_all), 0)};
    t.power[static_cast<std::size_t>(j)] = 1;
    terms.push_back(t);
  }
  std::vector<int> rows;
  for (int p = 0; p < res.screening.n_points(); ++p)
    if (res.screening.y.row(p).allFinite()) rows.push_back(p);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(rows.size()), k_all);
  Eigen::VectorXd y(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    x.row(static_cast<Eigen::Index>(i)) = res.screening.study.design.coded.row(rows[i]);
    y(static_cast<Eigen::Index>(i)) = res.screening.y(rows[i], r);
  }
  return doe::fit_surface(x, y, terms);
}

void add_warning(std::vector<std::string>& w, const io::PlotOutcome& o) {
  if (!o.is_drawn) w.push_back(o.warning);
}

/// The measured replicates of a load case rewritten in SI (curve.csv columns) for the figures.
std::vector<fs::path> measured_files(const Calibration& cal, int c, const fs::path& figures) {
  std::vector<fs::path> out;
  const auto& lt = cal.load_cases[static_cast<std::size_t>(c)];
  for (std::size_t k = 0; k < lt.curves.size(); ++k)
    for (std::size_t r = 0; r < lt.curves[k].force.size(); ++r) {
      const std::string name =
          fmt::format("measured_{}_{}_{}.csv", file_stem(lt.name), k + 1, r + 1);
      std::string csv = "displacement,force\n";
      for (std::size_t i = 0; i < lt.curves[k].force[r].size(); ++i)
        csv += fmt::format("{:.10g},{:.10g}\n", lt.curves[k].displacement[r][i],
                           lt.curves[k].force[r][i]);
      io::write_atomic(figures / name, csv);
      out.emplace_back(name);
    }
  return out;
}

}  // namespace

nlohmann::json calibration_json(const Calibration& cal, const CalibrationResult& res) {
  using nlohmann::json;
  json factors = json::array();
  for (std::size_t j = 0; j < cal.factors.size(); ++j) {
    const auto& f = cal.factors[j];
    const bool kept =
        std::find(res.kept.begin(), res.kept.end(), static_cast<int>(j)) != res.kept.end();
    factors.push_back({{"name", f.label},
                       {"key", f.factor.range.name},
                       {"unit", f.factor.unit},
                       {"low", f.factor.range.low},
                       {"high", f.factor.range.high},
                       {"fixed", f.fixed},
                       {"carried", kept},
                       {"calibrated", res.parameters[j]}});
  }
  json responses = json::array();
  for (std::size_t r = 0; r < cal.responses.size(); ++r) {
    const auto& resp = cal.responses[r];
    responses.push_back(
        {{"label", resp.label},
         {"load_case", cal.load_cases[static_cast<std::size_t>(resp.load_case)].name},
         {"result", resp.result},
         {"target", resp.target},
         {"sd", resp.sd},
         {"unit", resp.unit},
         {"weight", resp.weight},
         {"predicted", res.optimum.predicted[r]},
         {"confirmed", res.confirmed[r]},
         {"confirmed_relative_error", relative_error(resp, res.confirmed[r])}});
  }
  const auto stage = [&](const StageResult& st) {
    json points = json::array();
    for (int p = 0; p < st.n_points(); ++p) {
      json y = json::array();
      for (Eigen::Index r = 0; r < st.y.cols(); ++r)
        y.push_back(std::isfinite(st.y(p, r)) ? json(st.y(p, r)) : json(nullptr));
      json c = json::array();
      for (Eigen::Index j = 0; j < st.study.design.coded.cols(); ++j)
        c.push_back(st.study.design.coded(p, j));
      const double obj = st.objective[static_cast<std::size_t>(p)];
      points.push_back({{"coded", c},
                        {"responses", y},
                        {"objective", std::isfinite(obj) ? json(obj) : json(nullptr)},
                        {"status", st.status[static_cast<std::size_t>(p)]}});
    }
    return json{{"run", st.is_run},
                {"folder", st.folder.filename().string()},
                {"factors", labels_of(cal, st.factors)},
                {"design", st.study.design.name},
                {"points", points}};
  };
  const auto fit_json = [&](const doe::SurfaceFit& fit, const std::vector<std::string>& names) {
    json terms = json::array();
    for (std::size_t k = 0; k < fit.terms.size(); ++k)
      terms.push_back({{"term", doe::term_name(fit.terms[k], names)},
                       {"coefficient", fit.coefficients(static_cast<Eigen::Index>(k))},
                       {"t", fit.t(static_cast<Eigen::Index>(k))},
                       {"p", fit.p(static_cast<Eigen::Index>(k))}});
    json anova = json::array();
    for (const auto& row : fit.anova)
      anova.push_back(
          {{"source", row.source},
           {"ss", row.sum_of_squares},
           {"df", row.df},
           {"ms", std::isfinite(row.mean_square) ? json(row.mean_square) : json(nullptr)},
           {"f", std::isfinite(row.f) ? json(row.f) : json(nullptr)},
           {"p", std::isfinite(row.p) ? json(row.p) : json(nullptr)}});
    return json{{"terms", terms},
                {"anova", anova},
                {"r2", fit.r2},
                {"adjusted_r2", fit.adjusted_r2},
                {"predicted_r2", fit.predicted_r2},
                {"cv_percent", fit.cv_percent}};
  };
  json j = {{"tool", "stalkdem"},
            {"calibration", cal.name},
            {"factors", factors},
            {"responses", responses},
            {"notes", res.notes}};
  const std::vector<std::string> all_names = labels_of(cal, res.screening.factors);
  const std::vector<std::string> kept_names = labels_of(cal, res.kept);
  if (res.screening.is_run) {
    json s = stage(res.screening);
    json effects = json::array();
    for (std::size_t r = 0; r < res.screenings.size(); ++r) {
      json e = json::array();
      for (const auto& ef : res.screenings[r].effects)
        e.push_back({{"factor", cal.factors[static_cast<std::size_t>(ef.factor)].label},
                     {"effect", ef.effect},
                     {"t", ef.t},
                     {"p", ef.p},
                     {"significant", ef.is_significant}});
      effects.push_back({{"response", cal.responses[r].label},
                         {"method", method_name(res.screenings[r].method)},
                         {"t_critical", res.screenings[r].t_critical},
                         {"df", res.screenings[r].df},
                         {"effects", e}});
    }
    s["effects"] = effects;
    j["screening"] = s;
  }
  j["kept"] = kept_names;
  j["kept_because"] = res.kept_because;
  if (res.ascent.is_run) {
    json a = stage(res.ascent);
    a["best_step"] = res.best_step;
    a["direction"] =
        std::vector<double>(res.direction.data(), res.direction.data() + res.direction.size());
    j["ascent"] = a;
  }
  json ccd = stage(res.ccd);
  json coding = json::array();
  for (const auto& c : res.ccd_coding)
    coding.push_back({{"key", c.name}, {"low", c.low}, {"high", c.high}});
  ccd["coding"] = coding;
  ccd["alpha"] = res.ccd.study.design.alpha;
  json fits = json::array();
  for (std::size_t r = 0; r < res.ccd_fits.size(); ++r) {
    json f = fit_json(res.ccd_fits[r], kept_names);
    f["response"] = cal.responses[r].label;
    fits.push_back(f);
  }
  ccd["fits"] = fits;
  j["ccd"] = ccd;
  json earlier = json::array();
  for (const CcdRound& round : res.earlier_rounds) {
    json e = stage(round.stage);
    json c = json::array();
    for (const auto& f : round.coding)
      c.push_back({{"key", f.name}, {"low", f.low}, {"high", f.high}});
    e["coding"] = c;
    e["optimum"] = {
        {"coded", std::vector<double>(round.optimum.coded.data(),
                                      round.optimum.coded.data() + round.optimum.coded.size())},
        {"predicted", round.optimum.predicted}};
    earlier.push_back(e);
  }
  j["ccd_earlier_rounds"] = earlier;
  j["optimum"] = {
      {"coded", std::vector<double>(res.optimum.coded.data(),
                                    res.optimum.coded.data() + res.optimum.coded.size())},
      {"objective", res.optimum.objective},
      {"predicted", res.optimum.predicted}};
  j["confirm"] = stage(res.confirm);
  j["calibrated"] = calibrated_assignments(cal, res);
  return j;
}

std::vector<std::string> write_report(const Calibration& cal, const CalibrationResult& res,
                                      const fs::path& out, const std::string& gnuplot) {
  std::vector<std::string> warnings;
  const fs::path figures = out / "figures";
  fs::create_directories(figures);
  const std::vector<std::string> kept_names = labels_of(cal, res.kept);
  const int k = static_cast<int>(res.kept.size());
  std::string md = fmt::format("# Calibration `{}`\n\n", cal.name);
  if (!cal.description.empty()) md += cal.description + "\n\n";

  // Result first.
  md +=
      "## Result\n\n| target | measured | predicted at the optimum | confirmation run | error |\n"
      "|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < cal.responses.size(); ++r) {
    const auto& resp = cal.responses[r];
    md += fmt::format("| {} | {} {}{} | {} | {} | **{}** |\n", resp.label, g(resp.target, 6),
                      resp.unit, resp.sd > 0 ? fmt::format(" ± {}", g(resp.sd, 3)) : "",
                      g(res.optimum.predicted[r], 6), g(res.confirmed[r], 6),
                      pct(relative_error(resp, res.confirmed[r])));
  }
  md += "\nThe objective is J = Σ w ((y − t)/t)² over the targets (theory §22).\n";
  md += "\n| factor | key | calibrated value | how |\n|---|---|---|---|\n";
  for (std::size_t j = 0; j < cal.factors.size(); ++j) {
    const auto at = std::find(res.kept.begin(), res.kept.end(), static_cast<int>(j));
    const std::string how =
        at == res.kept.end()
            ? "fixed: not significant"
            : "calibrated (" + res.kept_because[static_cast<std::size_t>(at - res.kept.begin())] +
                  ")";
    md += fmt::format("| {} | `{}` | {} | {} |\n", cal.factors[j].label,
                      cal.factors[j].factor.range.name, value_of(cal.factors[j], res.parameters[j]),
                      how);
  }
  md +=
      "\nThe calibrated files are in `calibrated/`: `parameters.yaml` lists the values as `--set` "
      "assignments, and each load case is written with its specimen, ready to run (for "
      "example `stalk " +
      std::string("<test> calibrated/<case>.yaml`).\n\n");
  if (!res.notes.empty()) {
    md += "Decisions of the pipeline:\n\n";
    for (const auto& n : res.notes)
      md += "- " + n + "\n";
    md += "\n";
  }

  // 1. Screening.
  if (res.screening.is_run) {
    const int n_all = static_cast<int>(cal.factors.size());
    md += fmt::format("## 1. Screening: {} ({} runs per load case)\n\n",
                      res.screening.study.design.name, res.screening.n_points());
    md += "| factor | key | −1 | +1 | fixed when not significant |\n|---|---|---|---|---|\n";
    for (const auto& f : cal.factors)
      md += fmt::format("| {} | `{}` | {} | {} | {} |\n", f.label, f.factor.range.name,
                        value_of(f, f.factor.range.low), value_of(f, f.factor.range.high),
                        value_of(f, f.fixed));
    md += "\n" + points_table(cal, res.screening) + "\n";
    const std::vector<std::string> all_names = labels_of(cal, res.screening.factors);
    for (std::size_t r = 0; r < res.screenings.size(); ++r) {
      const doe::Screening& sc = res.screenings[r];
      md += fmt::format(
          "### Effects on {}\n\nTest: {} ({:.3g} degrees of freedom{}), α = {}: significant when "
          "|t| > {}.\n\n| rank | factor | effect | t | p | significant "
          "|\n|---|---|---|---|---|---|\n",
          cal.responses[r].label, method_name(sc.method), sc.df,
          sc.method == doe::ScreenMethod::lenth ? fmt::format(", PSE = {}", g(sc.pse, 4)) : "",
          g(sc.alpha, 3), g(sc.t_critical, 4));
      ParetoChart chart;
      chart.name = "pareto_" + response_stem(cal, r);
      chart.title = "Screening: standardised effects on " + cal.responses[r].label;
      chart.t_critical = sc.t_critical;
      chart.gnuplot = gnuplot;
      chart.line_label = fmt::format("|t| = {:.3g} (α = {:.3g})", sc.t_critical, sc.alpha);
      int rank = 1;
      for (const doe::Effect& e : sc.effects) {
        const std::string& name = all_names[static_cast<std::size_t>(e.factor)];
        md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", rank++, name, g(e.effect, 5),
                          g(e.t, 4), p_text(e.p), e.is_significant ? "**yes**" : "no");
        chart.terms.push_back(name), chart.t.push_back(e.t);
      }
      add_warning(warnings, draw_pareto(figures, chart));
      const doe::SurfaceFit reduced = reduced_fit(res, n_all, static_cast<Eigen::Index>(r));
      md += fmt::format("\n![Pareto chart](figures/{}.svg)\n\n", chart.name);
      md += fmt::format(
          "First-order model on the carried factors ({}): R² = {}, adjusted R² = {}; full "
          "first-order model: R² = {}.\n\n`{}`\n\n",
          fmt::join(kept_names, ", "), g(reduced.r2, 4), g(reduced.adjusted_r2, 4),
          g(res.screening_fits[r].r2, 4),
          doe::equation_text(reduced.terms, reduced.coefficients, all_names,
                             cal.responses[r].label + " (coded)"));
    }
    md += "Carried on: ";
    for (std::size_t i = 0; i < res.kept.size(); ++i)
      md += fmt::format("{}{} ({})", i ? ", " : "", kept_names[i], res.kept_because[i]);
    md += ".\n\n";
  }

  // 2. Ascent.
  if (res.ascent.is_run) {
    md += fmt::format(
        "## 2. Steepest ascent ({} points)\n\nDirection (coded, from −∇J of the "
        "first-order models): ",
        res.ascent.n_points());
    for (int i = 0; i < k; ++i)
      md += fmt::format("{}{} {:+.4g}", i ? ", " : "", kept_names[static_cast<std::size_t>(i)],
                        res.direction(i) / res.direction.cwiseAbs().maxCoeff());
    md += fmt::format(". Best point: step {} (objective {}).\n\n", res.best_step,
                      g(res.ascent.objective[static_cast<std::size_t>(res.best_step)], 4));
    md += points_table(cal, res.ascent, res.best_step) + "\n";
    md += "| step |";
    for (const auto& r : cal.responses)
      md += " error of " + r.label + " |";
    md += "\n|---|";
    for (std::size_t r = 0; r < cal.responses.size(); ++r)
      md += "---|";
    md += "\n";
    for (int p = 0; p < res.ascent.n_points(); ++p) {
      md += fmt::format("| {} |", p);
      for (std::size_t r = 0; r < cal.responses.size(); ++r)
        md += " " +
              pct(relative_error(cal.responses[r], res.ascent.y(p, static_cast<Eigen::Index>(r)))) +
              " |";
      md += "\n";
    }
    md += "\n";
  }

  // 3. CCD: the earlier rounds in brief, then the last in full.
  const int n_rounds = static_cast<int>(res.earlier_rounds.size()) + 1;
  for (std::size_t e = 0; e < res.earlier_rounds.size(); ++e) {
    const CcdRound& round = res.earlier_rounds[e];
    md += fmt::format("## 3. Central composite design, round {} of {}: {} points\n\n", e + 1,
                      n_rounds, round.stage.n_points());
    md += "| factor | −1 | 0 | +1 | optimum |\n|---|---|---|---|---|\n";
    for (int i = 0; i < k; ++i) {
      const auto& c = round.coding[static_cast<std::size_t>(i)];
      const auto& f = cal.factors[static_cast<std::size_t>(res.kept[static_cast<std::size_t>(i)])];
      md += fmt::format("| {} | {} | {} | {} | {} |\n", f.label, value_of(f, c.low),
                        value_of(f, c.centre()), value_of(f, c.high),
                        value_of(f, c.actual(round.optimum.coded(i))));
    }
    md += "\n" + points_table(cal, round.stage) + "\n";
    for (std::size_t r = 0; r < round.fits.size(); ++r)
      md += fmt::format(
          "- {}: quadratic model R² = {}, adjusted {}, predicted {}; {} at the "
          "optimum\n",
          cal.responses[r].label, g(round.fits[r].r2, 4), g(round.fits[r].adjusted_r2, 4),
          g(round.fits[r].predicted_r2, 4), g(round.optimum.predicted[r], 6));
    md += fmt::format(
        "\nThe next round is centred on this optimum, its half-ranges {} of "
        "these.\n\n",
        g(cal.stages.ccd_shrink, 3));
  }
  const doe::Design& ccd = res.ccd.study.design;
  md += n_rounds > 1 ? fmt::format(
                           "## 3. Central composite design, round {} of {}: {} points, "
                           "α = {}\n\n{}.\n\n",
                           n_rounds, n_rounds, res.ccd.n_points(), g(ccd.alpha, 4), ccd.name)
                     : fmt::format("## 3. Central composite design: {} points, α = {}\n\n{}.\n\n",
                                   res.ccd.n_points(), g(ccd.alpha, 4), ccd.name);
  md += "| factor | −α | −1 | 0 | +1 | +α |\n|---|---|---|---|---|---|\n";
  for (int i = 0; i < k; ++i) {
    const auto& c = res.ccd_coding[static_cast<std::size_t>(i)];
    const auto& f = cal.factors[static_cast<std::size_t>(res.kept[static_cast<std::size_t>(i)])];
    md +=
        fmt::format("| {} | {} | {} | {} | {} | {} |\n", f.label, value_of(f, c.actual(-ccd.alpha)),
                    value_of(f, c.low), value_of(f, c.centre()), value_of(f, c.high),
                    value_of(f, c.actual(ccd.alpha)));
  }
  md += "\n" + points_table(cal, res.ccd) + "\n";
  std::vector<doe::Factor> actual_factors = res.ccd_coding;
  for (int i = 0; i < k; ++i)
    actual_factors[static_cast<std::size_t>(i)].name = kept_names[static_cast<std::size_t>(i)];
  for (std::size_t r = 0; r < res.ccd_fits.size(); ++r) {
    const doe::SurfaceFit& fit = res.ccd_fits[r];
    const std::string label = cal.responses[r].label;
    md += fmt::format("### Quadratic model of {}\n\n", label);
    md += anova_table(fit, kept_names) + "\n" + fit_statistics(fit) + "\n";
    md += "Coded: `" + doe::equation_text(fit.terms, fit.coefficients, kept_names, label) + "`\n\n";
    try {
      const Eigen::VectorXd a =
          doe::actual_coefficients(fit.terms, fit.coefficients, actual_factors);
      md += "Actual units (";
      for (int i = 0; i < k; ++i) {
        const auto& f =
            cal.factors[static_cast<std::size_t>(res.kept[static_cast<std::size_t>(i)])];
        md += fmt::format("{}{} in {}", i ? ", " : "", kept_names[static_cast<std::size_t>(i)],
                          f.factor.unit.empty() ? "plain numbers" : f.factor.unit);
      }
      md += "): `" + doe::equation_text(fit.terms, a, kept_names, label) + "`\n\n";
    } catch (const std::invalid_argument&) {
    }
    const auto inf = influence(fit, kept_names);
    md += "Influence of the linear terms, by F: ";
    for (std::size_t i = 0; i < inf.size(); ++i)
      md += fmt::format("{}{} ({})", i ? " > " : "", inf[i].first, g(inf[i].second, 4));
    md += ". Significant terms (p < 0.05): ";
    std::vector<std::string> sig;
    for (std::size_t t = 1; t < fit.terms.size(); ++t)
      if (fit.p(static_cast<Eigen::Index>(t)) < 0.05)
        sig.push_back(doe::term_name(fit.terms[t], kept_names));
    md += sig.empty() ? "none" : fmt::format("{}", fmt::join(sig, ", "));
    md += ".\n\n";
    // Figures: predicted against simulated, and the surface over each pair.
    ParityChart parity;
    parity.name = "parity_" + response_stem(cal, r);
    parity.title = "Central composite design: " + label;
    parity.unit = cal.responses[r].unit;
    parity.gnuplot = gnuplot;
    for (int p = 0; p < res.ccd.n_points(); ++p)
      if (std::isfinite(res.ccd.y(p, static_cast<Eigen::Index>(r)))) {
        parity.simulated.push_back(res.ccd.y(p, static_cast<Eigen::Index>(r)));
        parity.predicted.push_back(fit.predict(ccd.coded.row(p).transpose()));
      }
    parity.confirm_simulated = res.confirmed[r];
    parity.confirm_predicted = res.optimum.predicted[r];
    add_warning(warnings, draw_parity(figures, parity));
    md += fmt::format("![predicted against simulated](figures/{}.svg)\n\n", parity.name);
    const doe::Surface surface = doe::Surface::of(fit);
    for (int a = 0; a < k; ++a)
      for (int b = a + 1; b < k; ++b) {
        SurfaceChart sc;
        sc.name = fmt::format("surface_{}_{}_{}", response_stem(cal, r),
                              file_stem(kept_names[static_cast<std::size_t>(a)]),
                              file_stem(kept_names[static_cast<std::size_t>(b)]));
        const auto& fa =
            cal.factors[static_cast<std::size_t>(res.kept[static_cast<std::size_t>(a)])];
        const auto& fb =
            cal.factors[static_cast<std::size_t>(res.kept[static_cast<std::size_t>(b)])];
        sc.title = fmt::format(
            "{}: the quadratic model (other factors at the optimum; dots: design "
            "points)",
            label);
        sc.x_label = kept_names[static_cast<std::size_t>(a)] +
                     (fa.factor.unit.empty() ? "" : " (" + fa.factor.unit + ")");
        sc.y_label = kept_names[static_cast<std::size_t>(b)] +
                     (fb.factor.unit.empty() ? "" : " (" + fb.factor.unit + ")");
        sc.z_label = label + " (" + cal.responses[r].unit + ")";
        sc.gnuplot = gnuplot;
        const auto& ca = res.ccd_coding[static_cast<std::size_t>(a)];
        const auto& cb = res.ccd_coding[static_cast<std::size_t>(b)];
        const int n = 41;
        Eigen::VectorXd x = res.optimum.coded;
        for (int i = 0; i < n; ++i)
          sc.x.push_back(ca.actual(-ccd.alpha + 2 * ccd.alpha * i / (n - 1)));
        for (int j = 0; j < n; ++j)
          sc.y.push_back(cb.actual(-ccd.alpha + 2 * ccd.alpha * j / (n - 1)));
        for (int i = 0; i < n; ++i) {
          sc.z.emplace_back();
          for (int j = 0; j < n; ++j) {
            x(a) = ca.coded(sc.x[static_cast<std::size_t>(i)]),
            x(b) = cb.coded(sc.y[static_cast<std::size_t>(j)]);
            sc.z.back().push_back(surface.value(x));
          }
        }
        for (int p = 0; p < res.ccd.n_points(); ++p)
          sc.point_x.push_back(ca.actual(ccd.coded(p, a))),
              sc.point_y.push_back(cb.actual(ccd.coded(p, b)));
        sc.optimum_x = ca.actual(res.optimum.coded(a)),
        sc.optimum_y = cb.actual(res.optimum.coded(b));
        add_warning(warnings, draw_surface(figures, sc));
        md += fmt::format("![response surface](figures/{}.svg)\n\n", sc.name);
      }
  }

  // 4. Optimum and confirmation.
  md += fmt::format(
      "## 4. Optimum and confirmation\n\nOptimum of the objective on the quadratic models "
      "within {} (coded): ",
      cal.stages.axial_region ? "±α" : "the cube ±1");
  for (int i = 0; i < k; ++i)
    md += fmt::format("{}{} = {:+.4f}", i ? ", " : "", kept_names[static_cast<std::size_t>(i)],
                      res.optimum.coded(i));
  md += fmt::format(
      " (objective {} predicted). The confirmation ran {} replicate{} of every load case "
      "there.\n\n",
      g(res.optimum.objective, 4), std::max<std::size_t>(1, cal.replicate_values.size()),
      cal.replicate_values.size() > 1 ? "s" : "");
  for (std::size_t c = 0; c < cal.load_cases.size(); ++c) {
    CurveChart cc;
    cc.name = "curves_" + file_stem(cal.load_cases[c].name);
    cc.title = cal.load_cases[c].name + ": the confirmation run against the targets";
    cc.simulated.push_back(
        fs::relative(res.confirm.run_folder(0, static_cast<int>(c)) / "curve.csv", figures));
    cc.simulated_labels.push_back("calibrated model");
    cc.gnuplot = gnuplot;
    cc.measured = measured_files(cal, static_cast<int>(c), figures);
    for (const auto& resp : cal.responses)
      if (resp.load_case == static_cast<int>(c) && resp.result.ends_with("force"))
        cc.target_forces.push_back(resp.target),
            cc.target_labels.push_back("target " + resp.result);
    add_warning(warnings, draw_curves(figures, cc));
    md += fmt::format("![curves](figures/{}.svg)\n\n", cc.name);
  }
  io::write_atomic(out / "report.md", md);
  io::write_atomic(out / "calibration.json", calibration_json(cal, res).dump(2) + "\n");
  return warnings;
}

}  // namespace stalk::calibrate
