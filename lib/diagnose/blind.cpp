#include "diagnose/blind.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/sha256.h"
#include "config/reader.h"
#include "diagnose/blind_schema.h"
#include "diagnose/report.h"

namespace stalk::diagnose {
namespace {

/// Gauss–Newton steps of the base model's calibration to the null specimens.
constexpr int kCalibrationIterations = 3;

/// A path as a YAML scalar (JSON's string syntax is YAML's double-quoted one).
std::string quoted(const std::filesystem::path& p) {
  return nlohmann::json(p.string()).dump();
}

bool has_effect(const Diagnosis& d, const EffectInfo* e) {
  return std::find(d.effects.begin(), d.effects.end(), e) != d.effects.end();
}

/// The truth model with every specimen at the largest bow truth.bow_sd allows, e₀ + 3 sd (e₀
/// the truth model's outline.bow), builds: else an input error on the key.
void check_most_bowed(const BlindTest& b, const config::Reader& t,
                      const material::Library& library) {
  const Diagnosis d = truth_diagnosis(b);
  std::vector<std::vector<std::string>> cases;  // one point: each load case at e₀ + 3 sd
  for (int c = 0; c < static_cast<int>(d.cases.size()); ++c) {
    std::string unit;
    double e0 = 0.0;
    try {
      e0 = base_value(d, c, kBowKey, {}, unit);
    } catch (const base::InputError& e) {
      t.fail("bow_sd", fmt::format("expected the truth model to give specimen.outline.bow, the "
                                   "bow its specimens scatter about; {}",
                                   e.what()));
    }
    cases.push_back({bow_override(e0 + 3 * b.truth.bow_sd)});
  }
  try {
    study::check_runs(point_study(d, {cases}), library);
  } catch (const base::InputError& e) {
    t.fail("bow_sd", fmt::format("expected a scatter whose most bowed specimen (e₀ + 3 sd) "
                                 "builds; {}",
                                 e.what()));
  }
}

}  // namespace

config::Document diagnosis_document(const BlindTest& b) {
  return config::Document::load_text(b.diagnosis_text, b.diagnosis_file.string(),
                                     std::filesystem::absolute(b.diagnosis_file).parent_path());
}

BlindTest read_blind_test(const config::Document& doc, const material::Library& library) {
  const config::Reader r(doc, blind_test_schema());
  BlindTest b;
  b.name = r.text("name");
  b.description = r.maybe_text("description").value_or("");
  b.folder = doc.folder();
  b.diagnosis_file = b.folder / r.text("diagnosis");
  if (!std::filesystem::is_regular_file(b.diagnosis_file))
    r.fail("diagnosis", "expected a diagnosis file, found none at " + b.diagnosis_file.string());
  b.diagnosis_text = config::Document::read_file(b.diagnosis_file);
  b.diagnosis_sha256 = base::sha256_hex(b.diagnosis_text);
  b.model = read_diagnosis_model(diagnosis_document(b), library);
  for (const DiagnosisCase& c : b.model.cases)
    if (c.test.empty()) r.fail("diagnosis", "expected its load cases to name their tests");

  const config::Reader t = r.map("truth");
  b.truth.set = t.has("set") ? t.text_list("set") : std::vector<std::string>{};
  b.truth.specimens = static_cast<int>(t.integer("specimens"));
  b.truth.diameter_cv = t.number("diameter_cv");
  b.truth.stiffness_scatter = t.number("stiffness_scatter");
  b.truth.stiffness_cv = t.number("stiffness_cv");
  b.truth.strength_cv = t.number("strength_cv");
  b.truth.noise = t.number("noise");
  b.truth.toe = t.number("toe");
  b.truth.toe_force = t.number("toe_force");
  b.truth.bow_sd = t.number("bow_sd");
  b.truth.refit = static_cast<int>(t.integer("refit"));
  const std::vector<config::Reader> wet = t.list("moisture");
  if (!wet.empty()) {
    b.truth.moisture.assign(b.model.cases.size(), -1.0);
    b.truth.moisture_sd.assign(b.model.cases.size(), 0.0);
    for (const config::Reader& m : wet) {
      const std::string data = m.text("data");
      const auto it = std::find_if(b.model.cases.begin(), b.model.cases.end(),
                                   [&](const DiagnosisCase& c) { return c.data == data; });
      if (it == b.model.cases.end())
        m.fail("data", fmt::format("expected one of the diagnosis' load cases, found '{}'", data));
      const auto c = static_cast<std::size_t>(it - b.model.cases.begin());
      if (b.truth.moisture[c] >= 0) m.fail("data", "this load case's moisture is given twice");
      b.truth.moisture[c] = m.number("content"), b.truth.moisture_sd[c] = m.number("sd");
    }
    for (std::size_t c = 0; c < b.model.cases.size(); ++c)
      if (b.truth.moisture[c] < 0)
        t.fail("moisture", fmt::format("expected every load case or none; '{}' has no content",
                                       b.model.cases[c].data));
  }

  study::check_runs(point_study(truth_diagnosis(b), {{{}}}), library);
  if (b.truth.bow_sd > 0) check_most_bowed(b, t, library);

  b.effects = read_effect_list(r, "effects");
  b.outside = read_effect_list(r, "outside");
  for (const EffectInfo* e : b.effects)
    if (!has_effect(b.model, e))
      r.fail("effects", fmt::format("{} is not among the diagnosis' effects: name it under "
                                    "`outside` to test an effect the diagnosis lacks",
                                    e->name));
  for (const EffectInfo* e : b.outside)
    if (has_effect(b.model, e))
      r.fail("outside",
             fmt::format("{} is among the diagnosis' effects: an outside truth must be one the "
                         "diagnosis lacks (leave it out of its `effects`)",
                         e->name));
  for (const std::string& text : r.text_list("levels")) {
    double v = 0;
    std::string unit;
    if (!study::split_quantity(text, v, unit) || !unit.empty() || !(v > 0))
      r.fail("levels", fmt::format("expected positive numbers of SDs, found '{}'", text));
    b.levels.push_back(v);
  }
  if (b.levels.empty() && !(b.effects.empty() && b.outside.empty()))
    r.fail("levels", "expected at least one level for the truth effects");
  b.nulls = static_cast<int>(r.integer("nulls"));
  b.seed = static_cast<std::uint64_t>(r.integer("seed"));
  b.workers = static_cast<int>(r.integer("workers"));
  if (b.effects.empty() && b.outside.empty() && b.nulls == 0)
    r.fail("nulls", "expected at least one dataset: name effects, outside effects or nulls");
  const config::Reader g = r.map("targets");
  b.targets.min_level = g.number("min_level");
  b.targets.top1 = g.number("top1");
  b.targets.top3 = g.number("top3");
  b.targets.null_false_positive = g.number("null_false_positive");
  b.targets.closure_ratio = g.number("closure_ratio");
  return b;
}

BlindResult run_blind_test(const BlindTest& b, const material::Library& library,
                           const std::filesystem::path& out, const DiagnosisControl& control) {
  BlindResult res;
  res.sealed = make_truth_datasets(b, library, out, control);
  const std::filesystem::path root = std::filesystem::absolute(out);

  // The base model calibrated to the null calibration dataset first, as a user calibrates a
  // model before diagnosing it: the recalibrated parameters join every diagnosis' `set`.
  {
    config::Document doc = diagnosis_document(b);
    doc.apply_override("dataset=" + quoted(std::filesystem::absolute(res.sealed.calibration)));
    doc.apply_override("signatures=" + quoted(root / "calibration" / "signatures"));
    doc.apply_override(fmt::format("iterations={}", kCalibrationIterations));
    doc.apply_override("confirm_effects=0");
    Diagnosis d = read_diagnosis(doc, library);
    d.workers = b.workers;
    if (control.on_stage)
      control.on_stage("calibration of the base model to the null specimens", -1);
    const DiagnosisResult r = run_diagnosis(d, library, out / "calibration", control);
    (void)write_report(d, r, out / "calibration");
    const ModelGap& g = r.confirmed.front();
    res.calibrated = g.overrides;
    res.calibrated.resize(b.model.cases.size());
    res.calibration_chi2_base = r.base.chi2, res.calibration_chi2 = g.chi2;
    res.calibration_n = g.n;
  }

  // Every diagnosis runs on its dataset alone, before the labels are opened.
  std::vector<Diagnosis> diagnoses;
  std::vector<DiagnosisResult> results;
  for (const std::string& id : res.sealed.ids) {
    config::Document doc = diagnosis_document(b);
    doc.apply_override("dataset=" + quoted(root / "datasets" / id));
    doc.apply_override("signatures=" + quoted(root / "signatures"));
    // Each load case's calibrated parameters after its own overrides (its base values may
    // differ from the others').
    for (std::size_t c = 0; c < b.model.cases.size(); ++c) {
      std::vector<std::string> set = b.model.cases[c].set;
      set.insert(set.end(), res.calibrated[c].begin(), res.calibrated[c].end());
      doc.apply_override(fmt::format("load_cases[{}].set={}", c, nlohmann::json(set).dump()));
    }
    Diagnosis d = read_diagnosis(doc, library);
    d.workers = b.workers;
    if (control.on_stage) control.on_stage("diagnosis of " + id, -1);
    DiagnosisResult r = run_diagnosis(d, library, out / "diagnoses" / id, control);
    (void)write_report(d, r, out / "diagnoses" / id);
    diagnoses.push_back(std::move(d));
    results.push_back(std::move(r));
  }

  // The labels opened: each diagnosis' outcome, and the oracle told the true effect.
  res.labels = open_labels(out, res.sealed.hash);
  for (std::size_t k = 0; k < res.labels.size(); ++k) {
    const TruthLabel& label = res.labels[k];
    const Diagnosis& d = diagnoses[k];
    const DiagnosisResult& r = results[k];
    BlindOutcome o;
    o.id = label.id;
    for (const int e : r.attribution.ranking)
      o.ranking.emplace_back(d.effects[static_cast<std::size_t>(e)]->name);
    o.verdict = r.verdict;
    const ModelGap* final_model = &r.confirmed.front();
    if (r.named >= 0) {
      o.named = d.effects[static_cast<std::size_t>(r.named)]->name;
      for (const ModelGap& g : r.confirmed)
        if (g.effect == r.named) final_model = &g;
      o.strength = final_model->strength;
    }
    o.chi2_base = r.base.chi2, o.chi2_final = final_model->chi2, o.closure = final_model->closure;
    o.n = final_model->n;
    if (label.kind == "effect") {
      const auto it = std::find_if(d.effects.begin(), d.effects.end(),
                                   [&](const EffectInfo* e) { return label.effect == e->name; });
      const int e = static_cast<int>(it - d.effects.begin());
      o.linear_strength = r.attribution.scores[static_cast<std::size_t>(e)].strength;
      const ModelGap* oracle = nullptr;
      for (const ModelGap& g : r.confirmed)
        if (g.effect == e) oracle = &g;
      ModelGap run;
      if (oracle == nullptr) {
        if (control.on_stage) control.on_stage("oracle of " + label.id, -1);
        run = recalibrate_with(d, library, r, e, out / "oracle" / label.id, control);
        oracle = &run;
      }
      o.oracle = true;
      o.oracle_chi2 = oracle->chi2, o.oracle_closure = oracle->closure;
      o.oracle_strength = oracle->strength;
    }
    res.outcomes.push_back(std::move(o));
  }
  return res;
}

}  // namespace stalk::diagnose
