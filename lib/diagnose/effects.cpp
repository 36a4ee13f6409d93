#include "diagnose/effects.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace stalk::diagnose {
namespace {

using specimen::BondValues;

const std::vector<EffectInfo> kLibrary{
    {"bast_core_stiffness", "bast stiffer and core softer than the one bond stiffness", 0.5, -0.9,
     9.0},
    {"bast_core_strength", "bast stronger and core weaker than the one bond strength", 0.5, -0.9,
     9.0},
    {"weak_interface", "a weak bast–core interface (its bonds softer and weaker)", 0.5, 0.0, 0.95},
    {"node_at_load", "a node at (or near) the loading point", 1.0, 0.0, 1.0},
    {"bond_damping", "loading-rate dependence: dashpots in the bonds", 0.2, 0.0, 5.0},
    {"strength_scatter", "Weibull scatter of the bond strength (coefficient of variation)", 0.3,
     0.0, 1.0},
    {"ellipticity", "an elliptic section, flattened along the load", 0.1, -0.45, 0.45},
    {"taper", "a taper along the stalk", 0.1, -0.45, 0.45},
    {"anisotropy", "axial bonds stiffer and stronger than transverse ones (fibres along z)", 0.5,
     -0.9, 9.0},
    {"moisture", "bonds softer and weaker where the specimens were wetter (per percentage point)",
     0.05, -0.5, 0.5},
    {"fixture_compliance", "compliance of the machine and fixture in series (µm/N)", 1.0, 0.0, 50.0,
     EffectKind::curve_transform},
};

std::string stiffness(double v) {
  return fmt::format("{:.10g} N/m^3", v);
}
std::string stress(double v) {
  return fmt::format("{:.10g} Pa", v);
}
std::string length(double v) {
  return fmt::format("{:.10g} mm", 1e3 * v);
}

/// Overrides scaling the stiffnesses and/or strengths of the families whose two materials are
/// {a, b}; false when there is no such family.
bool scale_families(const specimen::SpecimenSpec& sp, int a, int b, double stiffness_factor,
                    double strength_factor, std::vector<std::string>& out) {
  bool found = false;
  const std::array<int, 2> want{std::min(a, b), std::max(a, b)};
  for (std::size_t k = 0; k < sp.families.size(); ++k) {
    const auto& f = sp.families[k];
    if (f.materials != want) continue;
    found = true;
    const BondValues v = sp.bonds.merged(f.values);
    const std::string key = fmt::format("specimen.bonds.families[{}].", k);
    if (stiffness_factor != 1.0) {
      out.push_back(key + "normal_stiffness=" + stiffness(*v.normal_stiffness * stiffness_factor));
      out.push_back(key + "shear_stiffness=" + stiffness(*v.shear_stiffness * stiffness_factor));
    }
    if (strength_factor != 1.0) {
      out.push_back(
          key + "critical_normal_stress=" + stress(*v.critical_normal_stress * strength_factor));
      out.push_back(key +
                    "critical_shear_stress=" + stress(*v.critical_shear_stress * strength_factor));
    }
  }
  return found;
}

double weibull_cv(double m) {
  const double g1 = std::tgamma(1 + 1 / m), g2 = std::tgamma(1 + 2 / m);
  return std::sqrt(g2 / (g1 * g1) - 1);
}

}  // namespace

const std::vector<EffectInfo>& effect_library() {
  return kLibrary;
}

const EffectInfo* find_effect(const std::string& name) {
  for (const EffectInfo& e : kLibrary)
    if (name == e.name) return &e;
  return nullptr;
}

double weibull_modulus_for_cv(double cv) {
  if (!(cv > 0 && cv <= 1))
    throw std::invalid_argument("expected a coefficient of variation in (0, 1]");
  // CV(m) falls monotonically from ∞ (m → 0) to 0 (m → ∞): bisect on log m.
  double lo = std::log(0.5), hi = std::log(200.0);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (weibull_cv(std::exp(mid)) > cv ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

std::optional<std::vector<std::string>> effect_overrides(const EffectInfo& e, double s,
                                                         const BaseModel& base, std::string& why) {
  std::vector<std::string> out;
  const specimen::SpecimenSpec& sp = *base.spec;
  const std::string name = e.name;
  if (name == "fixture_compliance") return out;
  const bool layered = sp.layers.size() >= 2;
  const int bast = layered ? sp.layers.front().material : 0;
  const int core = layered ? sp.layers.back().material : 0;
  if (name == "bast_core_stiffness" || name == "bast_core_strength" || name == "weak_interface") {
    if (!layered || bast == core) {
      why = "the specimen's wall has one material: no bast and core to tell apart";
      return std::nullopt;
    }
    bool ok = true;
    if (name == "weak_interface") {
      ok = scale_families(sp, bast, core, 1 - s, 1 - s, out);
    } else {
      const bool stiff = name == "bast_core_stiffness";
      ok = scale_families(sp, bast, bast, stiff ? 1 + s : 1, stiff ? 1 : 1 + s, out) &&
           scale_families(sp, core, core, stiff ? 1 / (1 + s) : 1, stiff ? 1 : 1 / (1 + s), out);
    }
    if (!ok) {
      why =
          "the specimen has no bond family of that pair of materials (list it under "
          "bonds.families)";
      return std::nullopt;
    }
    if (s == 0) out.clear();
    return out;
  }
  if (name == "node_at_load") {
    if (sp.nodes.empty()) {
      why = "the specimen has no node";
      return std::nullopt;
    }
    const auto& node = sp.nodes.front();
    double target = base.loading_point;
    if (!(target > 0 && target < sp.length)) target = 0.5 * sp.length;
    // The node stays wholly inside the specimen.
    const double half = 0.5 * node.length;
    target = std::clamp(target, half, sp.length - half);
    if (s != 0)
      out.push_back(fmt::format("specimen.nodes[{}].position=", node.index) +
                    length(node.position + s * (target - node.position)));
    return out;
  }
  if (name == "bond_damping") {
    if (s != 0) out.push_back(fmt::format("bond_damping={:.10g}", base.bond_damping + s));
    return out;
  }
  if (name == "strength_scatter") {
    if (s == 0) return out;
    const double m0 = sp.scatter.strength_weibull_modulus;
    const double cv = (m0 > 0 ? weibull_cv(m0) : 0.0) + s;
    out.push_back(fmt::format("specimen.bonds.scatter.strength_weibull_modulus={:.10g}",
                              weibull_modulus_for_cv(std::min(cv, 1.0))));
    return out;
  }
  if (name == "anisotropy") {
    if (s == 0) return out;
    const auto& a = sp.anisotropy;
    out.push_back(
        fmt::format("specimen.bonds.anisotropy={{stiffness_ratio: {:.10g}, "
                    "strength_ratio: {:.10g}}}",
                    a.stiffness_ratio * (1 + s), a.strength_ratio * (1 + s)));
    return out;
  }
  if (name == "moisture") {
    const auto& m = sp.moisture;
    const double reference = m.given ? m.reference : base.reference_moisture;
    if (!std::isfinite(base.moisture) || !std::isfinite(reference)) {
      why = std::isfinite(base.moisture)
                ? "the calibration load cases' specimens give no moisture content"
                : "this load case's specimens do not all give a moisture content";
      return std::nullopt;
    }
    if (s == 0) return out;
    out.push_back(fmt::format(
        "specimen.moisture={{content: {:.10g}, reference: {:.10g}, stiffness_sensitivity: "
        "{:.10g}, strength_sensitivity: {:.10g}}}",
        base.moisture, reference, m.stiffness_sensitivity + s, m.strength_sensitivity + s));
    return out;
  }
  if (name == "ellipticity" || name == "taper") {
    if (s == 0) return out;
    const auto& o = sp.outline;
    double dx = o.diameter_x, dy = o.diameter_y, end = o.end_scale;
    if (name == "ellipticity")
      dx /= (1 - s), dy *= (1 - s);
    else
      end *= (1 - s);
    const bool circle = name == "taper" && o.shape == specimen::Shape::circle;
    const std::string size = circle ? "shape: circle, diameter: " + length(dx)
                                    : fmt::format("shape: ellipse, diameter_x: {}, diameter_y: {}",
                                                  length(dx), length(dy));
    // The whole outline map is replaced: what the effect leaves alone (the bow) is written too.
    out.push_back(fmt::format("specimen.outline={{{}, end_scale: {:.10g}, bow: {}}}", size, end,
                              length(o.bow)));
    return out;
  }
  throw std::logic_error("effect without overrides: " + name);
}

void series_curve(const std::vector<double>& d, const std::vector<double>& f,
                  const std::function<double(double)>& extra, std::vector<double>& out_d,
                  std::vector<double>& out_f) {
  out_d.clear(), out_f.clear();
  for (std::size_t k = 0; k < d.size(); ++k) {
    const double x = d[k] + extra(f[k]);
    if (!out_d.empty() && !(x > out_d.back())) continue;
    out_d.push_back(x), out_f.push_back(f[k]);
  }
}

void compliant_curve(const std::vector<double>& d, const std::vector<double>& f, double c,
                     std::vector<double>& out_d, std::vector<double>& out_f) {
  series_curve(
      d, f, [c](double force) { return c * force; }, out_d, out_f);
}

}  // namespace stalk::diagnose
