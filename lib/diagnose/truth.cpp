// The truth datasets of a blind test (blind.h, docs/theory.md §24): the truth model and its
// specimens, the sealed labels and the datasets (the strengths: truth_scales.cpp).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/sha256.h"
#include "base/splitmix.h"
#include "diagnose/blind.h"
#include "diagnose/evaluate.h"
#include "diagnose/truth_model.h"
#include "io/atomic_file.h"
#include "loadcase/curve_file.h"

namespace stalk::diagnose {
namespace truth_detail {
namespace {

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

}  // namespace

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

std::vector<std::string> truth_effect(const BlindTest& b, const TruthModel& t,
                                      const material::Library& library, const EffectInfo* e,
                                      double s, int c, const std::vector<std::string>& with,
                                      double moisture) {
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

namespace {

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

}  // namespace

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

std::vector<int> compared_features(const BlindTest& b) {
  std::vector<int> out;
  for (const std::string& name : b.model.features)
    if (const int f = feature_index(name); f >= 0) out.push_back(f);
  if (b.model.features.empty())
    for (int f = 0; f < n_features; ++f)
      out.push_back(f);
  return out;
}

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

namespace {

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  io::write_atomic(file, text);
}

}  // namespace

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

}  // namespace truth_detail

using namespace truth_detail;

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
