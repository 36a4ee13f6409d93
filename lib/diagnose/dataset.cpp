#include "diagnose/dataset.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "base/units.h"
#include "calibrate/calibration.h"
#include "calibrate/targets.h"
#include "config/document.h"
#include "config/reader.h"
#include "diagnose/dataset_schema.h"

namespace stalk::diagnose {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The SI dimension of a measured quantity: a curve feature's, else a test result's.
base::Dimension dimension_of(const std::string& name) {
  if (name == "load_drops") return base::dim::none;
  return calibrate::result_dimension(name);
}

double quantity(const config::Reader& r, const std::string& key, const std::string& text,
                const base::Dimension& want, const std::string& what) {
  base::Quantity q;
  try {
    q = base::parse_quantity(text);
  } catch (const std::invalid_argument& e) {
    r.fail(key, e.what());
  }
  if (q.dimension != want)
    r.fail(key, fmt::format("expected a value in {} for {}, found '{}'",
                            want.is_none() ? "no unit" : calibrate::unit_symbol(want), what, text));
  return q.value;
}

double unit_scale(const config::Reader& r, const char* key, const base::Dimension& d) {
  if (!r.has(key))
    r.fail(key, fmt::format("expected the unit of the curves' {} column (a curve has no units)",
                            d == base::dim::length ? "displacement" : "force"));
  try {
    const base::Quantity q = base::parse_quantity("1 " + r.text(key));
    if (q.dimension != d)
      throw std::invalid_argument("expected a unit of " + base::si_symbol(d) + ", found '" +
                                  r.text(key) + "'");
    return q.value;
  } catch (const std::invalid_argument& e) {
    r.fail(key, e.what());
  }
}

Measured summary_value(const config::Reader& s) {
  Measured m;
  m.name = s.text("feature");
  const base::Dimension d = dimension_of(m.name);
  m.unit = calibrate::unit_symbol(d);
  m.origin = s.maybe_text("source").value_or("summary");
  m.n = s.has("n") ? static_cast<int>(s.integer("n")) : 0;
  m.sd = kNaN;
  if (s.has("range") == s.has("mean"))
    s.fail("mean", "expected either `mean` (with `sd` if known) or `range: [low, high]`");
  if (s.has("mean")) {
    m.mean = quantity(s, "mean", s.text("mean"), d, m.name);
    if (s.has("sd")) m.sd = quantity(s, "sd", s.text("sd"), d, m.name);
    if (m.sd < 0) s.fail("sd", "expected a standard deviation of 0 or more");
  } else {
    if (s.has("n") && m.n < 2) s.fail("n", "expected at least 2 specimens behind a range");
    const std::vector<std::string> range = s.text_list("range");
    if (range.size() != 2) s.fail("range", "expected two values, [low, high]");
    const double lo = quantity(s, "range", range[0], d, m.name);
    const double hi = quantity(s, "range", range[1], d, m.name);
    if (!(hi > lo)) s.fail("range", "expected low below high");
    m.mean = 0.5 * (lo + hi);
    m.sd = (hi - lo) / (m.n >= 2 ? expected_normal_range(m.n) : 4.0);
    if (s.has("sd")) s.fail("sd", "expected `sd` with `mean`, not with `range`");
  }
  return m;
}

void read_curve(const std::filesystem::path& file, double ds, double fs,
                const base::SourceLocation& where, SpecimenRecord& sp) {
  calibrate::CurveTarget c;
  calibrate::read_replicate(file, ds, fs, where, c);
  sp.displacement = std::move(c.displacement.front()), sp.force = std::move(c.force.front());
}

DatasetCase read_case(const std::filesystem::path& folder, const FeatureOptions& options) {
  const std::filesystem::path meta = folder / "metadata.yaml";
  const config::Document doc = config::Document::load_file(meta);
  const config::Reader r(doc, metadata_schema());
  DatasetCase c;
  c.name = folder.filename().string(), c.folder = folder;
  c.test = r.text("test");
  c.description = r.maybe_text("description").value_or("");
  const std::vector<config::Reader> specimens = r.list("specimens");
  const std::vector<config::Reader> summaries = r.list("summaries");
  if (specimens.empty() && summaries.empty())
    r.fail("specimens",
           "expected at least one specimen (a replicate curve) or one summary value: the load "
           "case has no specimen");
  double ds = 1, fs = 1;
  if (!specimens.empty())
    ds = unit_scale(r, "displacement_unit", base::dim::length),
    fs = unit_scale(r, "force_unit", base::dim::force);
  std::set<std::string> ids, listed;
  for (const config::Reader& s : specimens) {
    SpecimenRecord sp;
    sp.id = s.text("id");
    if (!ids.insert(sp.id).second)
      s.fail("id", "expected a unique id, found '" + sp.id + "' again");
    sp.curve = folder / s.text("curve");
    if (!std::filesystem::is_regular_file(sp.curve))
      s.fail("curve", "expected the curve file " + sp.curve.string() + ", which does not exist");
    if (!listed.insert(std::filesystem::weakly_canonical(sp.curve).string()).second)
      s.fail("curve", "expected each curve once: another specimen names " + s.text("curve"));
    const std::pair<const char*, std::optional<double>*> fields[] = {{"diameter", &sp.diameter},
                                                                     {"wall", &sp.wall},
                                                                     {"moisture", &sp.moisture},
                                                                     {"speed", &sp.speed}};
    for (const auto& [key, field] : fields)
      if (s.has(key)) {
        *field = s.number(key);
      }
    sp.section = s.maybe_text("section").value_or("");
    read_curve(sp.curve, ds, fs, s.location_of("curve"), sp);
    sp.features = curve_features(sp.displacement, sp.force, options);
    c.specimens.push_back(std::move(sp));
  }
  // Every curve in the folder is a replicate of the metadata: none is left out unseen.
  std::vector<std::string> unlisted;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.is_regular_file() && e.path().extension() == ".csv" &&
        listed.count(std::filesystem::weakly_canonical(e.path()).string()) == 0)
      unlisted.push_back(e.path().filename().string());
  std::sort(unlisted.begin(), unlisted.end());
  if (!unlisted.empty())
    r.fail("specimens", fmt::format("the folder holds curves no specimen names ({}): list each "
                                    "under `specimens` or move it out (no replicate is dropped)",
                                    fmt::join(unlisted, ", ")));
  if (!c.specimens.empty())
    for (int k = 0; k < n_features; ++k) {
      Measured m;
      const FeatureInfo& fi = kFeatures[static_cast<std::size_t>(k)];
      m.name = fi.name, m.unit = fi.unit, m.origin = "curves";
      for (const SpecimenRecord& sp : c.specimens) {
        m.values.push_back(sp.features[static_cast<std::size_t>(k)]);
        if (!std::isfinite(m.values.back())) m.missing_ids.push_back(sp.id);
      }
      const Stats st = stats(m.values);
      m.mean = st.mean, m.sd = st.sd, m.n = st.n;
      c.measured.push_back(std::move(m));
    }
  for (const config::Reader& s : summaries) {
    Measured m = summary_value(s);
    if (c.find(m.name) != nullptr && c.find(m.name)->origin == "curves")
      s.fail("feature", "expected a quantity the curves do not give already: " + m.name);
    if (c.find(m.name) != nullptr) s.fail("feature", "expected one summary of " + m.name);
    c.measured.push_back(std::move(m));
  }
  return c;
}

}  // namespace

const Measured* DatasetCase::find(const std::string& n) const {
  for (const Measured& m : measured)
    if (m.name == n) return &m;
  return nullptr;
}

const DatasetCase* Dataset::find(const std::string& n) const {
  for (const DatasetCase& c : cases)
    if (c.name == n) return &c;
  return nullptr;
}

double expected_normal_range(int n) {
  // Tippett (1925); Pearson & Hartley, Biometrika Tables, Table 27.
  static constexpr std::array<double, 24> d2{
      0,     0,     1.128, 1.693, 2.059, 2.326, 2.534, 2.704, 2.847, 2.970, 3.078, 3.173,
      3.258, 3.336, 3.407, 3.472, 3.532, 3.588, 3.640, 3.689, 3.735, 3.778, 3.819, 3.858};
  if (n < 2) throw std::invalid_argument("the expected range needs n >= 2");
  if (n < static_cast<int>(d2.size())) return d2[static_cast<std::size_t>(n)];
  // Beyond the table: d₂ ≈ 2 Φ⁻¹((n − 0.375)/(n + 0.25)), twice the expected maximum by
  // Blom's plotting position (Φ⁻¹ by bisection).
  const double p = (n - 0.375) / (n + 0.25);
  double lo = 0, hi = 10;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 2 * lo;
}

Dataset read_dataset(const std::filesystem::path& folder, const FeatureOptions& options) {
  if (!std::filesystem::is_directory(folder))
    throw base::InputError({folder.string()}, "dataset",
                           "expected a dataset folder (one subfolder per load case)");
  Dataset ds;
  ds.folder = folder;
  ds.name = std::filesystem::weakly_canonical(folder).filename().string();
  if (std::filesystem::is_regular_file(folder / "dataset.yaml")) {
    const config::Document doc = config::Document::load_file(folder / "dataset.yaml");
    const config::Reader r(doc, dataset_schema());
    ds.name = r.maybe_text("name").value_or(ds.name);
    ds.description = r.maybe_text("description").value_or("");
  }
  std::vector<std::filesystem::path> subs;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.is_directory()) subs.push_back(e.path());
  std::sort(subs.begin(), subs.end());
  for (const auto& sub : subs) {
    if (!std::filesystem::is_regular_file(sub / "metadata.yaml")) {
      bool has_curves = false;
      for (const auto& e : std::filesystem::directory_iterator(sub))
        has_curves = has_curves || e.path().extension() == ".csv";
      if (has_curves)
        throw base::InputError({(sub / "metadata.yaml").string()}, "test",
                               "expected metadata.yaml beside the curves of this load case");
      continue;
    }
    ds.cases.push_back(read_case(sub, options));
  }
  if (ds.cases.empty())
    throw base::InputError({folder.string()}, "dataset",
                           "expected at least one load-case subfolder with a metadata.yaml");
  return ds;
}

}  // namespace stalk::diagnose
