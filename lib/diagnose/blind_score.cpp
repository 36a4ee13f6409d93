#include "diagnose/blind_score.h"

#include <algorithm>
#include <cmath>

#include <boost/math/distributions/beta.hpp>

#include <fmt/format.h>

#include "io/atomic_file.h"

namespace stalk::diagnose {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string truth_name(const TruthLabel& l) {
  return l.kind == "null" ? "none" : l.kind == "outside" ? "outside: " + l.effect : l.effect;
}

std::string outcome_name(const BlindOutcome& o) {
  return o.named.empty() ? o.verdict : o.named;
}

void add(Rate& r, bool hit) {
  ++r.total;
  r.hits += hit ? 1 : 0;
}

std::string percent(const Rate& r) {
  return r.total > 0 ? fmt::format("{:.0f} % ({}/{})", 100 * r.value(), r.hits, r.total) : "—";
}

/// A bound of an interval in percent: whole, unless rounding would put it at 0 or 100 % where it
/// is not (99.68 % is "99.7").
std::string bound(double p) {
  const std::string whole = fmt::format("{:.0f}", 100 * p);
  if ((whole == "0" && p > 0) || (whole == "100" && p < 1)) return fmt::format("{:.1f}", 100 * p);
  return whole;
}

/// "88 % (7/8; 95 % CI 47–99.7 %)", or "—" over no datasets.
std::string percent_ci(const Rate& r) {
  if (r.total == 0) return "—";
  const Interval ci = clopper_pearson(r);
  return fmt::format("{:.0f} % ({}/{}; 95 % CI {}–{} %)", 100 * r.value(), r.hits, r.total,
                     bound(ci.low), bound(ci.high));
}

/// One closure in percent, or "—" where there was no gap above the noise floor to close.
std::string closure_cell(double closure) {
  return std::isfinite(closure) ? fmt::format("{:.0f} %", 100 * closure) : "—";
}

/// "a % (b %), n datasets", or "—" over none: the closure's mean (median), the strength
/// error recalibrated (linear).
std::string two_percents(double a, double b, int n) {
  if (n == 0) return "—";
  return fmt::format("{:.0f} % ({:.0f} %), {} datasets", 100 * a, 100 * b, n);
}
std::string closure_text(const BlindScore& s) {
  return two_percents(s.closure_ratio, s.closure_ratio_median, s.closure_n);
}
std::string strength_text(const BlindScore& s) {
  return two_percents(s.strength_error, s.linear_strength_error, s.strength_n);
}

}  // namespace

Interval clopper_pearson(const Rate& r, double confidence) {
  Interval ci;
  if (r.total <= 0) return ci;
  const double alpha = 1.0 - confidence;
  const double x = r.hits, n = r.total;
  if (r.hits > 0)
    ci.low = boost::math::quantile(boost::math::beta_distribution<double>(x, n - x + 1), alpha / 2);
  if (r.hits < r.total)
    ci.high =
        boost::math::quantile(boost::math::beta_distribution<double>(x + 1, n - x), 1 - alpha / 2);
  return ci;
}

BlindScore score_blind_test(const Targets& targets, const std::vector<TruthLabel>& labels,
                            const std::vector<BlindOutcome>& outcomes) {
  BlindScore s;
  std::vector<double> ratios, errors, linear_errors;
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const TruthLabel& l = labels[k];
    const BlindOutcome& o = outcomes[k];
    if (l.kind == "effect") {
      const bool first = !o.ranking.empty() && o.ranking.front() == l.effect;
      const auto end = o.ranking.begin() + std::min<std::ptrdiff_t>(3, o.ranking.size());
      const bool three = std::find(o.ranking.begin(), end, l.effect) != end;
      add(s.top1_by_level[l.level], first);
      add(s.top3_by_level[l.level], three);
      add(s.named_by_level[l.level], o.named == l.effect);
      if (l.level >= targets.min_level - 1e-9) {
        add(s.top1, first), add(s.top3, three), add(s.named, o.named == l.effect);
        if (o.oracle && o.oracle_closure > 0) ratios.push_back(o.closure / o.oracle_closure);
        if (o.oracle && l.strength > 0) {
          errors.push_back(std::abs(o.oracle_strength - l.strength) / l.strength);
          linear_errors.push_back(std::abs(o.linear_strength - l.strength) / l.strength);
        }
      }
    } else if (l.kind == "null") {
      add(s.null_false_positive, !o.named.empty());
    } else {
      add(s.unexplained, o.verdict == "unexplained");
      add(s.outside_named, !o.named.empty());
    }
    const std::string t = truth_name(l), c = outcome_name(o);
    if (std::find(s.truths.begin(), s.truths.end(), t) == s.truths.end()) s.truths.push_back(t);
    if (std::find(s.outcomes.begin(), s.outcomes.end(), c) == s.outcomes.end())
      s.outcomes.push_back(c);
  }
  std::sort(s.truths.begin(), s.truths.end());
  std::sort(s.outcomes.begin(), s.outcomes.end());
  s.confusion.assign(s.truths.size(), std::vector<int>(s.outcomes.size(), 0));
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const auto i = std::find(s.truths.begin(), s.truths.end(), truth_name(labels[k]));
    const auto j = std::find(s.outcomes.begin(), s.outcomes.end(), outcome_name(outcomes[k]));
    ++s.confusion[static_cast<std::size_t>(i - s.truths.begin())]
                 [static_cast<std::size_t>(j - s.outcomes.begin())];
  }
  s.closure_n = static_cast<int>(ratios.size());
  for (const double x : ratios)
    s.closure_ratio += x / s.closure_n;
  s.closure_ratio_median = median(ratios);
  s.strength_n = static_cast<int>(errors.size());
  s.strength_error = median(errors), s.linear_strength_error = median(linear_errors);
  s.top1_met = s.top1.total > 0 && s.top1.value() >= targets.top1;
  s.top3_met = s.top3.total > 0 && s.top3.value() >= targets.top3;
  s.null_met = s.null_false_positive.total > 0 &&
               s.null_false_positive.value() <= targets.null_false_positive;
  s.closure_met = s.closure_n > 0 && s.closure_ratio >= targets.closure_ratio;
  return s;
}

nlohmann::json targets_json(const Targets& t) {
  return {{"min_level", t.min_level},
          {"top1", t.top1},
          {"top3", t.top3},
          {"null_false_positive", t.null_false_positive},
          {"closure_ratio", t.closure_ratio}};
}

nlohmann::json score_json(const BlindScore& s) {
  const auto rate = [](const Rate& x) {
    const Interval ci = clopper_pearson(x);
    return nlohmann::json{
        {"hits", x.hits}, {"total", x.total}, {"value", x.value()}, {"ci95", {ci.low, ci.high}}};
  };
  const auto by_level = [&](const std::map<double, Rate>& m) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& [level, x] : m)
      j.push_back({{"level", level}, {"rate", rate(x)}});
    return j;
  };
  return {{"top1", rate(s.top1)},
          {"top3", rate(s.top3)},
          {"named", rate(s.named)},
          {"top1_by_level", by_level(s.top1_by_level)},
          {"top3_by_level", by_level(s.top3_by_level)},
          {"named_by_level", by_level(s.named_by_level)},
          {"null_false_positive", rate(s.null_false_positive)},
          {"unexplained_recall", rate(s.unexplained)},
          {"outside_named", rate(s.outside_named)},
          {"closure_ratio", s.closure_ratio},
          {"closure_ratio_median", s.closure_ratio_median},
          {"closure_n", s.closure_n},
          {"strength_error_median", s.strength_error},
          {"linear_strength_error_median", s.linear_strength_error},
          {"strength_n", s.strength_n},
          {"met",
           {{"top1", s.top1_met},
            {"top3", s.top3_met},
            {"null_false_positive", s.null_met},
            {"closure_ratio", s.closure_met}}}};
}

nlohmann::json confusion_json(const BlindScore& s) {
  return {{"truths", s.truths}, {"outcomes", s.outcomes}, {"counts", s.confusion}};
}

nlohmann::json truth_json(const TruthSettings& t) {
  return {{"set", t.set},
          {"specimens", t.specimens},
          {"diameter_cv", t.diameter_cv},
          {"stiffness_scatter", t.stiffness_scatter},
          {"stiffness_cv", t.stiffness_cv},
          {"strength_cv", t.strength_cv},
          {"noise", t.noise},
          {"toe", t.toe},
          {"toe_force", t.toe_force},
          {"bow_sd", t.bow_sd},
          {"moisture", t.moisture},
          {"moisture_sd", t.moisture_sd},
          {"refit", t.refit}};
}

nlohmann::json blind_json(const BlindTest& b, const BlindResult& r, const BlindScore& s) {
  nlohmann::json datasets = nlohmann::json::array();
  for (std::size_t k = 0; k < r.labels.size(); ++k) {
    const TruthLabel& l = r.labels[k];
    const BlindOutcome& o = r.outcomes[k];
    datasets.push_back({{"id", l.id},
                        {"truth",
                         {{"kind", l.kind},
                          {"effect", l.effect},
                          {"level", l.level},
                          {"strength", l.strength},
                          {"clamped", l.clamped},
                          {"seed", l.seed}}},
                        {"ranking", o.ranking},
                        {"verdict", o.verdict},
                        {"named", o.named},
                        {"strength", o.strength},
                        {"linear_strength", o.linear_strength},
                        {"chi2_base", o.chi2_base},
                        {"chi2", o.chi2_final},
                        {"n", o.n},
                        {"closure", o.closure},
                        {"oracle", o.oracle ? nlohmann::json{{"chi2", o.oracle_chi2},
                                                             {"closure", o.oracle_closure},
                                                             {"strength", o.oracle_strength}}
                                            : nlohmann::json()}});
  }
  nlohmann::json scales = nlohmann::json::array();
  for (const EffectScale& sc : r.sealed.scales)
    scales.push_back({{"effect", sc.effect},
                      {"per_sd", sc.per_sd},
                      {"row", sc.row},
                      {"linear", sc.linear},
                      {"reached", sc.reached},
                      {"strength", sc.strength},
                      {"clamped", sc.clamped},
                      {"level", sc.level},
                      {"tried", sc.tried},
                      {"refitted", sc.refitted}});
  return {{"name", b.name},
          {"diagnosis", b.model.name},
          {"diagnosis_sha256", b.diagnosis_sha256},
          {"truth", truth_json(b.truth)},
          {"seed", b.seed},
          {"labels_sha256", r.sealed.hash},
          {"calibration",
           {{"set", r.calibrated},
            {"chi2_base", r.calibration_chi2_base},
            {"chi2", r.calibration_chi2},
            {"n", r.calibration_n}}},
          {"scales", scales},
          {"targets", targets_json(b.targets)},
          {"score", score_json(s)},
          {"confusion", confusion_json(s)},
          {"datasets", datasets}};
}

std::string score_lines(const Targets& targets, const BlindScore& s) {
  // A target with no dataset to score (a run of nulls alone has no effect dataset) is neither
  // met nor missed.
  const auto mark = [](int scored, bool met) {
    return scored == 0 ? "nothing to score" : met ? "met" : "NOT met";
  };
  std::string t;
  t += fmt::format("  top-1 {} (target {:.0f} %, {})\n", percent_ci(s.top1), 100 * targets.top1,
                   mark(s.top1.total, s.top1_met));
  t += fmt::format("  top-3 {} (target {:.0f} %, {})\n", percent_ci(s.top3), 100 * targets.top3,
                   mark(s.top3.total, s.top3_met));
  t += fmt::format("  named by the verdict {}\n", percent_ci(s.named));
  t += fmt::format("  null false positives {} (target at most {:.0f} %, {})\n",
                   percent_ci(s.null_false_positive), 100 * targets.null_false_positive,
                   mark(s.null_false_positive.total, s.null_met));
  t += fmt::format("  unexplained recall {}, outside truths named as an effect {}\n",
                   percent_ci(s.unexplained), percent_ci(s.outside_named));
  t += fmt::format("  closure over the oracle's {} (target {:.0f} %, {})\n", closure_text(s),
                   100 * targets.closure_ratio, mark(s.closure_n, s.closure_met));
  t += fmt::format("  strength error, recalibrated (linear), median {}", strength_text(s));
  return t;
}

std::string score_markdown(const Targets& targets, const BlindScore& s) {
  std::string md =
      "## Score\n\nEach rate with its exact (Clopper–Pearson) 95 % interval.\n\n"
      "| measure | value | target |\n|---|---|---|\n";
  const auto row = [&](const std::string& what, const std::string& value, const std::string& t) {
    md += fmt::format("| {} | {} | {} |\n", what, value, t);
  };
  const std::string at = fmt::format("effects at ≥ {:g} SD", targets.min_level);
  row("top-1, " + at, percent_ci(s.top1), fmt::format("≥ {:.0f} %", 100 * targets.top1));
  row("top-3, " + at, percent_ci(s.top3), fmt::format("≥ {:.0f} %", 100 * targets.top3));
  row("named by the verdict, " + at, percent_ci(s.named), "");
  row("null false positives", percent_ci(s.null_false_positive),
      fmt::format("≤ {:.0f} %", 100 * targets.null_false_positive));
  row("unexplained recall (outside truths)", percent_ci(s.unexplained), "");
  row("outside truths named as an effect", percent_ci(s.outside_named), "");
  row("closure over the oracle's, mean (median)", closure_text(s),
      fmt::format("≥ {:.0f} %", 100 * targets.closure_ratio));
  row("strength error, recalibrated (linear), median", strength_text(s), "");
  md +=
      "\nPer level (every effect dataset):\n\n| level (SD) | top-1 | top-3 | named "
      "|\n|---|---|---|---|\n";
  for (const auto& [level, x] : s.top1_by_level)
    md += fmt::format("| {:.3g} | {} | {} | {} |\n", level, percent(x),
                      percent(s.top3_by_level.at(level)), percent(s.named_by_level.at(level)));
  return md;
}

std::string confusion_markdown(const BlindScore& s) {
  std::string md =
      "\n## Confusion matrix\n\nTruth (rows) against the verdict (the effect it names, or "
      "its word).\n\n| truth |";
  for (const std::string& c : s.outcomes)
    md += fmt::format(" {} |", c);
  md += "\n|---|";
  for (std::size_t j = 0; j < s.outcomes.size(); ++j)
    md += "---|";
  md += "\n";
  for (std::size_t i = 0; i < s.truths.size(); ++i) {
    md += fmt::format("| {} |", s.truths[i]);
    for (const int n : s.confusion[i])
      md += n ? fmt::format(" {} |", n) : " · |";
    md += "\n";
  }
  return md;
}

std::string datasets_markdown(const std::vector<TruthLabel>& labels,
                              const std::vector<BlindOutcome>& outcomes,
                              const std::vector<std::string>& reports) {
  std::string md =
      "\n## Datasets\n\n| id | truth | level (SD) | strength | ranking (first 3) | verdict | "
      "χ² base → reported (n) | closure | oracle closure | oracle strength |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const TruthLabel& l = labels[k];
    const BlindOutcome& o = outcomes[k];
    const std::vector<std::string> top(
        o.ranking.begin(), o.ranking.begin() + std::min<std::ptrdiff_t>(3, o.ranking.size()));
    md += fmt::format(
        "| [{0}]({12}) | {1} | {2} | {3} | {4} | {5} | {6:.1f} → {7:.1f} ({8}) "
        "| {9} | {10} | {11} |\n",
        l.id, truth_name(l),
        l.kind == "null" ? "" : fmt::format("{:.3g}{}", l.level, l.clamped ? " (clamped)" : ""),
        l.kind == "null" ? "" : fmt::format("{:.4g}", l.strength), fmt::join(top, ", "),
        o.named.empty() ? o.verdict : o.verdict + ": " + o.named, o.chi2_base, o.chi2_final, o.n,
        closure_cell(o.closure), o.oracle ? closure_cell(o.oracle_closure) : "",
        o.oracle ? fmt::format("{:.4g}", o.oracle_strength) : "", reports[k]);
  }
  return md;
}

void write_blind_report(const BlindTest& b, const BlindResult& r, const BlindScore& s,
                        const std::filesystem::path& out) {
  std::string md = fmt::format("# Blind test {}\n\n{}\n\n", b.name, b.description);
  md += fmt::format(
      "Diagnosis `{}` (the file's sha256 `{}`) on {} datasets, {} specimens per load case; "
      "labels sealed before the diagnoses ran, sha256 `{}` (labels.json, seed {}).\n\n",
      b.diagnosis_file.filename().string(), b.diagnosis_sha256.substr(0, 12), r.labels.size(),
      b.truth.specimens, r.sealed.hash, b.seed);
  md += fmt::format(
      "The truth model: the diagnosis' base model with `{}`; specimen scatter: diameter CV "
      "{:.3g}, bond stiffness CV {:.3g} and strength CV {:.3g} between specimens, bond "
      "stiffness ±{:.3g} within one; seating toe {:.3g} mm mean (F_t {:.3g} of the peak); "
      "force noise SD {:.3g} of the peak{}.\n\n",
      fmt::join(b.truth.set, "`, `"), b.truth.diameter_cv, b.truth.stiffness_cv,
      b.truth.strength_cv, b.truth.stiffness_scatter, 1e3 * b.truth.toe, b.truth.toe_force,
      b.truth.noise,
      b.truth.bow_sd > 0
          ? fmt::format("; each specimen's bow scattered with SD {:.3g} mm about the truth "
                        "model's",
                        1e3 * b.truth.bow_sd)
          : "");
  md += fmt::format(
      "The diagnosis' base model was first calibrated to the null calibration dataset "
      "(truth/calibration, its own specimens): χ² {:.1f} → {:.1f} over {} rows "
      "([report](calibration/report.md)); every diagnosis starts from it (load case 1: `{}`).\n\n",
      r.calibration_chi2_base, r.calibration_chi2, r.calibration_n,
      r.calibrated.empty() ? "" : fmt::format("{}", fmt::join(r.calibrated.front(), "`, `")));
  md += score_markdown(b.targets, s);
  md += fmt::format(
      "\n## Strengths\n\nA level counts what recalibration cannot absorb: the nominal truth "
      "model's change of the compared rows, each in its replicate SD (the null specimens'), "
      "less its least-squares fit by the absorbed base parameters' sensitivities; L is the "
      "norm of the rest. Each truth effect's strength per SD, linear, is its reference strength "
      "over L there; then per level k one run at s_lin = k · per SD, the level L it reaches, "
      "and s = s_lin k / L. The row named is the one with the largest share of the rest.{}\n\n"
      "| effect | strength per SD | largest row "
      "| per level: s_lin → L → s{} |\n|---|---|---|---|\n",
      b.truth.refit > 0
          ? fmt::format(
                " Then each s is tried with the truth model's absorbed base parameters refitted "
                "to its shift (up to {} trust-region steps, a run each): the level L′ they leave "
                "sets s ← s k / L′ until L′ is within 10 % of k (three tries at most); a "
                "strength whose L′ stays outside is marked clamped at its L′.",
                b.truth.refit)
          : "",
      b.truth.refit > 0 ? "; refit: s → L′, …" : "");
  for (const EffectScale& sc : r.sealed.scales) {
    std::vector<std::string> per;
    for (std::size_t v = 0; v < sc.strength.size(); ++v) {
      std::string refit;
      if (v < sc.tried.size())
        for (std::size_t i = 0; i < sc.tried[v].size(); ++i)
          refit += fmt::format("{}{:.4g} → {:.2f}", i == 0 ? "; refit: " : ", ", sc.tried[v][i],
                               sc.refitted[v][i]);
      const double linear_s =
          v < sc.tried.size() && !sc.tried[v].empty() ? sc.tried[v][0] : sc.strength[v];
      per.push_back(fmt::format("{:.4g} → {:.2f} → {:.4g}{}{}", sc.linear[v], sc.reached[v],
                                linear_s, refit, sc.clamped[v] ? " (clamped)" : ""));
    }
    md += fmt::format("| {} | {:.4g} | {} | {} |\n", sc.effect, sc.per_sd, sc.row,
                      fmt::join(per, "; "));
  }
  md += confusion_markdown(s);
  std::vector<std::string> reports;
  for (const TruthLabel& l : r.labels)
    reports.push_back("diagnoses/" + l.id + "/report.md");
  md += datasets_markdown(r.labels, r.outcomes, reports);
  std::filesystem::create_directories(out);
  io::write_atomic_all(
      {{out / "report.md", md}, {out / "score.json", blind_json(b, r, s).dump(2) + "\n"}});
}

}  // namespace stalk::diagnose
