#include "calibrate/calibration.h"

#include <cmath>

#include <fmt/format.h>

#include "base/units.h"
#include "calibrate/calibration_schema.h"
#include "calibrate/targets.h"
#include "config/reader.h"
#include "loadcase/registry.h"

namespace stalk::calibrate {

namespace dim = base::dim;

base::Dimension result_dimension(const std::string& name) {
  const auto ends = [&](const char* s) { return name.ends_with(s); };
  if (ends("force")) return dim::force;
  if (ends("displacement")) return dim::length;
  if (name == "initial_stiffness" || ends(".stiffness")) return base::Dimension::of(1, 0, -2);
  if (ends("work") || ends("work_to_peak") || ends("work_to_failure"))
    return base::Dimension::of(1, 2, -2);
  if (ends("slope")) return base::Dimension::of(1, 0, -2);
  if (ends("strength") || ends("modulus")) return dim::pressure;
  if (ends("flexural_rigidity")) return base::Dimension::of(1, 3, -2);
  if (ends("second_moment")) return base::Dimension::of(0, 4, 0);
  if (ends("area")) return base::Dimension::of(0, 2, 0);
  if (ends("length") || ends("diameter") || ends("span") || ends("wall")) return dim::length;
  return dim::none;  // strains, ratios, counts
}

std::string unit_symbol(const base::Dimension& d) {
  if (d == dim::force) return "N";
  if (d == dim::length) return "m";
  if (d == base::Dimension::of(1, 0, -2)) return "N/m";
  if (d == base::Dimension::of(1, 2, -2)) return "J";
  if (d == dim::pressure) return "Pa";
  if (d == base::Dimension::of(1, 3, -2)) return "N m^2";
  return d.is_none() ? "" : base::si_symbol(d);
}

std::vector<std::string> result_names(const loadcase::LoadCase& lc) {
  loadcase::Curve c;
  for (int k = 0; k < 3; ++k) {
    c.time.push_back(k), c.displacement.push_back(1e-3 * k), c.force.push_back(1.0 + k);
    c.fx.push_back(0), c.fy.push_back(0), c.fz.push_back(0), c.broken.push_back(0);
    c.kinetic.push_back(0), c.bond_strain.push_back(0), c.external_work.push_back(1);
  }
  const nlohmann::json derived = lc.kind->derive(lc, c, loadcase::derive(c));
  std::vector<std::string> names;
  for (const auto& [name, v] : study::flat_results({{"derived", derived}}))
    names.push_back(name);
  return names;
}

namespace {

study::Study one_case_study(const Calibration& cal, const LoadCaseTargets& lc) {
  study::Study s;
  s.name = cal.name, s.folder = cal.folder, s.load_cases = {lc.name}, s.case_sets = {lc.set};
  s.design.coded.resize(1, 0);
  s.design.kind = {doe::PointKind::centre};
  study::expand_runs(s);
  return s;
}

void read_target(Calibration& cal, int c, const config::Reader& t, const loadcase::LoadCase& lc) {
  LoadCaseTargets& lt = cal.load_cases[static_cast<std::size_t>(c)];
  const double weight = t.number("weight");
  if (t.has("result") == t.has("curve"))
    t.fail("result", "expected either `result` with `value`, or `curve`");
  if (t.has("result")) {
    Response r;
    r.load_case = c, r.result = t.text("result"), r.weight = weight;
    const std::vector<std::string> names = result_names(lc);
    if (std::find(names.begin(), names.end(), r.result) == names.end()) {
      std::string known;
      for (const auto& n : names)
        known += (known.empty() ? "" : ", ") + n;
      t.fail("result", fmt::format("expected a result of the {} test ({}), found '{}'",
                                   lc.kind->name, known, r.result));
    }
    if (!t.has("value")) t.fail("value", "expected the measured value of " + r.result);
    base::Quantity q;
    try {
      q = base::parse_quantity(t.text("value"));
    } catch (const std::invalid_argument& e) {
      t.fail("value", e.what());
    }
    const base::Dimension want = result_dimension(r.result);
    if (q.dimension != want)
      t.fail("value", fmt::format("expected a value in {} for {}, found '{}'",
                                  want.is_none() ? "no unit" : unit_symbol(want), r.result,
                                  t.text("value")));
    if (q.value == 0.0) t.fail("value", "expected a non-zero target (errors are relative to it)");
    r.target = q.value, r.unit = unit_symbol(want);
    r.label = fmt::format("{}: {}", lt.name, r.result);
    cal.responses.push_back(r);
    return;
  }
  const auto scale = [&](const char* key, base::Dimension d) {
    if (!t.has(key)) t.fail(key, "expected the unit of the curve's column (a curve has no units)");
    try {
      const base::Quantity q = base::parse_quantity("1 " + t.text(key));
      if (q.dimension != d) throw std::invalid_argument("expected a unit of " + base::si_symbol(d));
      return q.value;
    } catch (const std::invalid_argument& e) {
      t.fail(key, e.what());
    }
  };
  const double ds = scale("displacement_unit", dim::length), fs = scale("force_unit", dim::force);
  CurveTarget curve;
  for (const std::string& f : t.text_list("curve"))
    read_replicate(cal.folder / f, ds, fs, t.location_of("curve"), curve);
  if (curve.files.empty()) t.fail("curve", "expected at least one replicate file");
  const int n = static_cast<int>(t.integer("stations"));
  resample(curve, n);
  if (curve.stations.back() > lt.stop_displacement * (1 + 1e-9))
    t.fail("curve", fmt::format("the curves reach {:.4g} mm but the load case stops at {:.4g} mm: "
                                "set stop.displacement in `set`",
                                1e3 * curve.stations.back(), 1e3 * lt.stop_displacement));
  const int index = static_cast<int>(lt.curves.size());
  for (int s = 0; s < n; ++s) {
    Response r;
    r.load_case = c, r.curve = index, r.station = s, r.weight = weight / n;
    r.target = curve.mean[static_cast<std::size_t>(s)],
    r.sd = curve.sd[static_cast<std::size_t>(s)];
    r.unit = "N";
    if (r.target == 0.0) t.fail("curve", "the mean force at a station is zero");
    r.label = fmt::format("{}: force at {:.4g} mm", lt.name,
                          1e3 * curve.stations[static_cast<std::size_t>(s)]);
    cal.responses.push_back(r);
  }
  lt.curves.push_back(std::move(curve));
}

}  // namespace

Calibration read_calibration(const config::Document& doc, const material::Library& library) {
  const config::Reader r(doc, calibration_schema());
  Calibration cal;
  cal.name = r.text("name");
  cal.description = r.maybe_text("description").value_or("");
  cal.folder = doc.folder();
  cal.workers = static_cast<int>(r.integer("workers"));

  for (const config::Reader& f : r.list("factors")) {
    CalFactor cf;
    cf.factor = study::read_factor(f);
    cf.label =
        f.maybe_text("name").value_or(doe::factor_letter(static_cast<int>(cal.factors.size())));
    cf.fixed = cf.factor.range.centre();
    if (f.has("fixed")) {
      std::string unit;
      if (!study::split_quantity(f.text("fixed"), cf.fixed, unit) || unit != cf.factor.unit)
        f.fail("fixed", fmt::format("expected a value in the unit of low ('{}'), found '{}'",
                                    cf.factor.unit, f.text("fixed")));
    }
    for (const CalFactor& other : cal.factors) {
      if (other.factor.range.name == cf.factor.range.name)
        f.fail("key", "the key is already a factor");
      if (other.label == cf.label) f.fail("name", "the name is already a factor's");
    }
    cal.factors.push_back(cf);
  }
  if (cal.factors.empty()) r.fail("factors", "expected at least one factor");

  const std::vector<config::Reader> cases = r.list("load_cases");
  if (cases.empty()) r.fail("load_cases", "expected at least one load case");
  for (const config::Reader& c : cases) {
    LoadCaseTargets lt;
    lt.name = c.text("case");
    lt.set = c.has("set") ? c.text_list("set") : std::vector<std::string>{};
    cal.load_cases.push_back(lt);
    const study::Study one = one_case_study(cal, cal.load_cases.back());
    study::check_run(one, one.runs.front(), library);
    const loadcase::LoadCase lc = study::read_run(one, one.runs.front(), library);
    cal.load_cases.back().stop_displacement = lc.stop.displacement;
    const std::vector<config::Reader> targets = c.list("targets");
    if (targets.empty()) c.fail("targets", "expected at least one target");
    for (const config::Reader& t : targets)
      read_target(cal, static_cast<int>(cal.load_cases.size()) - 1, t, lc);
  }

  const config::Reader sc = r.map("screening");
  Stages& st = cal.stages;
  st.screen = !sc.boolean("skip");
  st.screening_runs = static_cast<int>(sc.integer("runs"));
  st.screening_centre = static_cast<int>(sc.integer("centre_points"));
  st.alpha = sc.number("significance");
  const std::string method = sc.text("method");
  st.method = method == "anova"   ? doe::ScreenMethod::anova
              : method == "lenth" ? doe::ScreenMethod::lenth
                                  : doe::ScreenMethod::automatic;
  st.keep_min = static_cast<int>(sc.integer("keep_min"));
  st.keep_max = static_cast<int>(sc.integer("keep_max"));
  if (st.keep_max < st.keep_min)
    sc.fail("keep_max", fmt::format("expected at least keep_min ({})", st.keep_min));
  if (st.screen && cal.factors.size() > 23)
    r.fail("factors", "expected at most 23 factors for a Plackett-Burman screening");
  if (!st.screen && static_cast<int>(cal.factors.size()) > 6)
    sc.fail("skip",
            "expected at most 6 factors without a screening (the central composite "
            "design of more is too large)");
  if (st.screen) {
    try {
      (void)doe::plackett_burman(static_cast<int>(cal.factors.size()), st.screening_runs);
    } catch (const std::invalid_argument& e) {
      sc.fail("runs", e.what());
    }
  }
  const config::Reader as = r.map("ascent");
  st.climb = !as.boolean("skip");
  st.ascent_step = as.number("step");
  st.ascent_steps = static_cast<int>(as.integer("steps"));
  const config::Reader cc = r.map("ccd");
  st.ccd = study::read_ccd_options(cc);
  st.min_half_range = cc.number("min_half_range");
  st.ccd_rounds = static_cast<int>(cc.integer("rounds"));
  st.ccd_shrink = cc.number("shrink");
  st.axial_region = r.map("optimise").text("region") == "axial";
  const config::Reader cf = r.map("confirm");
  if (cf.has("replicates")) {
    const config::Reader rep = cf.map("replicates");
    cal.replicate_key = rep.text("key");
    cal.replicate_values = rep.text_list("values");
    if (cal.replicate_values.empty()) rep.fail("values", "expected at least one value");
  }

  // Every factor at its low, high and fixed value in every load case (nothing runs).
  study::Study check;
  check.name = cal.name, check.folder = cal.folder;
  for (const auto& lt : cal.load_cases)
    check.load_cases.push_back(lt.name), check.case_sets.push_back(lt.set);
  for (const CalFactor& f : cal.factors)
    check.factors.push_back(f.factor);
  const int k = static_cast<int>(cal.factors.size());
  check.design.coded.resize(3, k);
  for (int j = 0; j < k; ++j) {
    const auto& f = cal.factors[static_cast<std::size_t>(j)];
    check.design.coded(0, j) = -1, check.design.coded(1, j) = 1;
    check.design.coded(2, j) = f.factor.range.coded(f.fixed);
  }
  check.design.kind.assign(3, doe::PointKind::factorial);
  study::expand_runs(check);
  study::check_runs(check, library);
  return cal;
}

}  // namespace stalk::calibrate
