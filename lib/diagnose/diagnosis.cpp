#include "diagnose/diagnosis.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <fmt/format.h>

#include "base/units.h"
#include "calibrate/calibration.h"
#include "config/reader.h"
#include "diagnose/dataset_schema.h"
#include "loadcase/load_case.h"
#include "loadcase/registry.h"
#include "scene/scene.h"

namespace stalk::diagnose {
namespace {

const char* const kDefaultAbsorb[] = {
    "specimen.bonds.normal_stiffness", "specimen.bonds.shear_stiffness", "specimen.bonds.radius",
    "specimen.bonds.critical_normal_stress", "specimen.bonds.critical_shear_stress"};

/// The documents of load case c with the base overrides and `extra`: the load case's and its
/// specimen's.
struct CaseDocuments {
  config::Document load_case, specimen;
  loadcase::InputOverrides others;
};

CaseDocuments case_documents(const Diagnosis& d, int c, const std::vector<std::string>& extra) {
  const study::Study s = point_study(d, {{extra}});
  const study::Run& run =
      s.runs[static_cast<std::size_t>(c) * std::max<std::size_t>(1, d.replicate_values.size())];
  std::vector<std::string> own;
  loadcase::InputOverrides others;
  loadcase::split_overrides(run.overrides, own, others);
  config::Document doc = study::load_case_file(s, run.load_case);
  for (const std::string& o : own)
    doc.apply_override(o);
  const config::Reader r(doc, loadcase::load_case_schema());
  config::Document sp = scene::load_specimen(r, doc);
  for (const std::string& o : others.specimen)
    sp.apply_override(o);
  return {std::move(doc), std::move(sp), std::move(others)};
}

/// The node at key path "a.b[2].c" below `root` (undefined when absent).
YAML::Node node_at(const YAML::Node& root, const std::string& path) {
  YAML::Node n = YAML::Clone(root);
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = std::min(path.find('.', start), path.size());
    std::string part = path.substr(start, dot - start);
    int index = -1;
    const auto digits = [](const std::string& t) {
      return !t.empty() && t.size() < 9 &&
             std::all_of(t.begin(), t.end(), [](unsigned char ch) { return std::isdigit(ch); });
    };
    if (const auto br = part.find('['); br != std::string::npos) {
      const auto close = part.find(']', br);
      const std::string inner =
          close == std::string::npos ? "" : part.substr(br + 1, close - br - 1);
      if (!digits(inner)) return YAML::Node(YAML::NodeType::Undefined);
      index = std::stoi(inner);
      part = part.substr(0, br);
    } else if (digits(part)) {
      index = std::stoi(part), part.clear();
    }
    if (!part.empty()) {
      if (!n.IsMap() || !n[part]) return YAML::Node(YAML::NodeType::Undefined);
      n = n[part];
    }
    if (index >= 0) {
      if (!n.IsSequence() || index >= static_cast<int>(n.size()))
        return YAML::Node(YAML::NodeType::Undefined);
      n = n[static_cast<std::size_t>(index)];
    }
    start = dot + 1;
  }
  return n;
}

std::string last_part(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

}  // namespace

study::Study point_study(const Diagnosis& d,
                         const std::vector<std::vector<std::vector<std::string>>>& points) {
  study::Study s;
  s.name = d.name, s.folder = d.folder, s.common = d.common;
  s.workers = d.workers > 0 ? d.workers : study::every_core_workers();
  for (const DiagnosisCase& c : d.cases)
    s.load_cases.push_back(c.load_case), s.case_sets.push_back(c.set);
  const std::size_t n_rep = std::max<std::size_t>(1, d.replicate_values.size());
  int index = 0;
  for (std::size_t p = 0; p < points.size(); ++p)
    for (std::size_t c = 0; c < d.cases.size(); ++c)
      for (std::size_t q = 0; q < n_rep; ++q) {
        study::Run run;
        run.index = index++, run.point = static_cast<int>(p), run.load_case = d.cases[c].load_case;
        run.overrides = d.common;
        run.overrides.insert(run.overrides.end(), d.cases[c].set.begin(), d.cases[c].set.end());
        run.first_factor = static_cast<int>(run.overrides.size());
        const auto& extra = points[p].size() > c ? points[p][c] : points[p].front();
        run.overrides.insert(run.overrides.end(), extra.begin(), extra.end());
        if (!d.replicate_values.empty()) {
          run.replicate = d.replicate_values[q];
          run.overrides.push_back(d.replicate_key + "=" + run.replicate);
        }
        s.runs.push_back(std::move(run));
      }
  return s;
}

namespace {

/// The mean moisture content over the specimens of the dataset's load cases that `take`
/// accepts (by diagnosis case index); NaN when one of them gives none, or none has specimens.
double mean_moisture(const Diagnosis& d, const std::function<bool(int)>& take) {
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < static_cast<int>(d.cases.size()); ++k) {
    if (!take(k)) continue;
    const DatasetCase* dc = d.dataset.find(d.cases[static_cast<std::size_t>(k)].data);
    if (dc == nullptr) return std::numeric_limits<double>::quiet_NaN();
    for (const SpecimenRecord& sp : dc->specimens) {
      if (!sp.moisture) return std::numeric_limits<double>::quiet_NaN();
      sum += *sp.moisture, ++n;
    }
  }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

ResolvedBase resolve_base(const Diagnosis& d, int c, const std::vector<std::string>& extra,
                          const material::Library& library) {
  const study::Study s = point_study(d, {{extra}});
  const loadcase::LoadCase lc = study::read_run(
      s, s.runs[static_cast<std::size_t>(c) * std::max<std::size_t>(1, d.replicate_values.size())],
      library);
  const CaseDocuments docs = case_documents(d, c, extra);
  ResolvedBase rb;
  rb.spec = specimen::read_spec(docs.specimen, library);
  rb.base.loading_point = lc.position;
  rb.base.bond_damping = lc.scene.settings.bond_damping;
  rb.base.moisture = mean_moisture(d, [c](int k) { return k == c; });
  rb.base.reference_moisture =
      mean_moisture(d, [&d](int k) { return !d.cases[static_cast<std::size_t>(k)].held_out; });
  return rb;
}

std::vector<std::string> resolution_overrides(const Diagnosis& d, int c,
                                              const material::Library& library) {
  const specimen::SpecimenSpec spec =
      specimen::read_spec(case_documents(d, c, {}).specimen, library);
  return {fmt::format("specimen.particle.radius={:.10g} m", spec.particle_radius * d.resolution),
          fmt::format("specimen.particle.contact_radius={:.10g} m",
                      spec.contact_radius * d.resolution)};
}

double base_value(const Diagnosis& d, int c, const std::string& key,
                  const std::vector<std::string>& extra, std::string& si_unit) {
  const CaseDocuments docs = case_documents(d, c, extra);
  const bool in_specimen = key.starts_with(loadcase::kSpecimenPrefix);
  const std::string path = in_specimen ? key.substr(loadcase::kSpecimenPrefix.size()) : key;
  const YAML::Node n = node_at(in_specimen ? docs.specimen.root() : docs.load_case.root(), path);
  if (!n.IsDefined() || !n.IsScalar())
    throw base::InputError({d.cases[static_cast<std::size_t>(c)].load_case}, key,
                           fmt::format("expected the model's files to give {} a value (load case "
                                       "{}): a parameter left at its default cannot be scaled; "
                                       "give it in `set`",
                                       key, d.cases[static_cast<std::size_t>(c)].load_case));
  base::Quantity q;
  try {
    q = base::parse_quantity(n.Scalar());
  } catch (const std::invalid_argument& e) {
    throw base::InputError(
        {d.cases[static_cast<std::size_t>(c)].load_case}, key,
        fmt::format("expected a number (with its unit) to scale, found '{}'", n.Scalar()));
  }
  si_unit = q.dimension.is_none() ? "" : base::si_symbol(q.dimension);
  return q.value;
}

std::vector<const EffectInfo*> read_effect_list(const config::Reader& r, const std::string& key) {
  std::vector<const EffectInfo*> out;
  if (!r.has(key)) return out;
  for (const std::string& name : r.text_list(key)) {
    const EffectInfo* e = find_effect(name);
    if (e == nullptr) {
      std::string names;
      for (const EffectInfo& k : effect_library())
        names += (names.empty() ? "" : ", ") + std::string(k.name);
      r.fail(key, fmt::format("expected effects of the library ({}), found '{}'", names, name));
    }
    if (std::find(out.begin(), out.end(), e) != out.end())
      r.fail(key, fmt::format("expected each effect once, found {} twice", name));
    out.push_back(e);
  }
  return out;
}

Diagnosis read_diagnosis_model(const config::Document& doc, const material::Library& library) {
  const config::Reader r(doc, diagnosis_schema());
  Diagnosis d;
  d.name = r.text("name");
  d.description = r.maybe_text("description").value_or("");
  d.folder = doc.folder();
  d.common = r.has("set") ? r.text_list("set") : std::vector<std::string>{};
  d.alpha = r.number("significance");
  d.control = r.text("control") == "holm" ? Control::holm : Control::benjamini_hochberg;
  d.assumed_cv = r.number("assumed_cv");
  d.resolution = r.number("resolution");
  if (d.resolution != 0 &&
      (d.resolution < 0.5 || d.resolution > 2 || std::abs(d.resolution - 1) < 0.05))
    r.fail("resolution", fmt::format("expected 0 (no resolution run) or a particle-size factor "
                                     "in [0.5, 0.95] or [1.05, 2], found {:g}",
                                     d.resolution));
  d.resolution_covariance = r.text("resolution_covariance") == "diagonal"
                                ? ResolutionCovariance::diagonal
                                : ResolutionCovariance::rank_one;
  d.signature_strengths.clear();
  for (const std::string& text : r.text_list("signature_strengths")) {
    double v = 0;
    std::string unit;
    if (!study::split_quantity(text, v, unit) || !unit.empty() || !(v > 0) ||
        (d.signature_strengths.empty() ? v != 1 : !(v > d.signature_strengths.back())))
      r.fail("signature_strengths",
             fmt::format("expected multiples of the reference strength, 1 first and rising "
                         "([1], [1, 2, 4]), found '{}'",
                         text));
    d.signature_strengths.push_back(v);
  }
  if (d.signature_strengths.empty() || d.signature_strengths.size() > 4)
    r.fail("signature_strengths",
           fmt::format("expected 1 to 4 strengths, found {}", d.signature_strengths.size()));
  d.confirm_effects = static_cast<int>(r.integer("confirm_effects"));
  d.iterations = static_cast<int>(r.integer("iterations"));
  d.feature_options.toe_compensation = r.boolean("toe_compensation");
  d.workers = static_cast<int>(r.integer("workers"));
  if (r.has("signatures")) d.signatures = d.folder / r.text("signatures");
  if (r.has("replicates")) {
    const config::Reader rep = r.map("replicates");
    d.replicate_key = rep.text("key");
    d.replicate_values = rep.text_list("values");
    if (d.replicate_values.empty()) rep.fail("values", "expected at least one value");
  }
  const std::vector<config::Reader> cases = r.list("load_cases");
  if (cases.empty()) r.fail("load_cases", "expected at least one load case");
  for (const config::Reader& c : cases) {
    DiagnosisCase dc;
    dc.data = c.text("data"), dc.load_case = c.text("case");
    dc.set = c.has("set") ? c.text_list("set") : std::vector<std::string>{};
    dc.held_out = c.boolean("held_out");
    for (const DiagnosisCase& other : d.cases)
      if (other.data == dc.data) c.fail("data", "the dataset's " + dc.data + " is paired twice");
    d.cases.push_back(dc);
    const int index = static_cast<int>(d.cases.size()) - 1;
    const study::Study one = point_study(d, {{{}}});
    const study::Run& run = one.runs[static_cast<std::size_t>(index) *
                                     std::max<std::size_t>(1, d.replicate_values.size())];
    study::check_run(one, run, library);
    const loadcase::LoadCase lc = study::read_run(one, run, library);
    d.cases.back().test = lc.kind->name;
    d.cases.back().results = calibrate::result_names(lc);
  }
  if (std::all_of(d.cases.begin(), d.cases.end(), [](const auto& c) { return c.held_out; }))
    r.fail("load_cases", "expected at least one load case not held out");

  if (r.has("absorb")) {
    for (const config::Reader& a : r.list("absorb"))
      d.absorb.push_back({a.text("key"), a.maybe_text("name").value_or(last_part(a.text("key"))),
                          a.number("step")});
  } else {
    for (const char* key : kDefaultAbsorb)
      d.absorb.push_back({key, last_part(key), 0.1});
  }
  const std::vector<config::Reader> absorbs =
      r.has("absorb") ? r.list("absorb") : std::vector<config::Reader>{};
  for (std::size_t c = 0; c < d.cases.size(); ++c)
    for (std::size_t j = 0; j < d.absorb.size(); ++j) {
      std::string unit;
      try {
        (void)base_value(d, static_cast<int>(c), d.absorb[j].key, {}, unit);
      } catch (const base::InputError& e) {
        if (j < absorbs.size()) absorbs[j].fail("key", e.message());
        throw;
      }
    }

  if (d.resolution != 0)
    for (std::size_t c = 0; c < d.cases.size(); ++c) {
      const int ci = static_cast<int>(c);
      const study::Study one = point_study(d, {{resolution_overrides(d, ci, library)}});
      try {
        study::check_run(one, one.runs[c * std::max<std::size_t>(1, d.replicate_values.size())],
                         library);
      } catch (const base::InputError& e) {
        r.fail("resolution", fmt::format("expected a model that builds with its particles × {:g} "
                                         "in load case {}: {}",
                                         d.resolution, d.cases[c].load_case, e.message()));
      }
    }

  if (r.has("effects")) {
    d.effects = read_effect_list(r, "effects");
  } else {
    for (const EffectInfo& e : effect_library())
      d.effects.push_back(&e);
  }
  if (r.has("features")) d.features = r.text_list("features");
  return d;
}

Diagnosis read_diagnosis(const config::Document& doc, const material::Library& library) {
  const config::Reader r(doc, diagnosis_schema());
  const std::filesystem::path data = doc.folder() / r.text("dataset");
  if (!std::filesystem::is_directory(data))
    r.fail("dataset", "expected a dataset folder, found no folder at " + data.string());
  Diagnosis d = read_diagnosis_model(doc, library);
  d.dataset = read_dataset(data, d.feature_options);

  const std::vector<std::string>& wanted = d.features;
  const std::vector<config::Reader> cases = r.list("load_cases");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const config::Reader& c = cases[i];
    DiagnosisCase& dc = d.cases[i];
    const DatasetCase* dcase = d.dataset.find(dc.data);
    if (dcase == nullptr) {
      std::string names;
      for (const DatasetCase& k : d.dataset.cases)
        names += (names.empty() ? "" : ", ") + k.name;
      c.fail("data",
             fmt::format("expected a load case of the dataset ({}), found '{}'", names, dc.data));
    }
    if (dc.test != dcase->test)
      c.fail("case", fmt::format("the dataset's {} holds {} tests but load case '{}' is a {} test",
                                 dc.data, dcase->test, dc.load_case, dc.test));
    for (const Measured& m : dcase->measured) {
      if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), m.name) == wanted.end())
        continue;
      if (feature_index(m.name) < 0 &&
          std::find(dc.results.begin(), dc.results.end(), m.name) == dc.results.end())
        throw base::InputError(
            {(dcase->folder / "metadata.yaml").string()}, "feature",
            fmt::format("expected a curve feature or a result of the {} test ({}), found '{}'",
                        dc.test, fmt::join(dc.results, ", "), m.name));
      dc.quantities.push_back(m.name);
    }
    if (dc.quantities.empty())
      c.fail("data", "expected at least one quantity of `features` measured in " + dc.data);
  }
  for (const std::string& w : wanted)
    if (std::none_of(d.cases.begin(), d.cases.end(), [&](const DiagnosisCase& c) {
          return std::find(c.quantities.begin(), c.quantities.end(), w) != c.quantities.end();
        }))
      r.fail("features", fmt::format("no load case of the dataset measures '{}'", w));
  return d;
}

}  // namespace stalk::diagnose
