#include "specimen/specimen.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "base/error.h"
#include "base/splitmix.h"
#include "neighbor/cell_grid.h"
#include "neighbor/plane_hash.h"
#include "specimen/cross_section.h"

namespace stalk::specimen {
namespace {

using base::Vec2;
using base::Vec3;

int layer_id(std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<int>(it - names.begin());
  names.push_back(name);
  return static_cast<int>(names.size()) - 1;
}

// One particle of a cross-section template, before it is given its station.
struct Placed {
  Vec2 p;
  int material;
  int layer;
  int ring;  ///< -1 for cavity (lattice) particles
};

// Fills what the diaphragm rings leave of the cavity with an advancing front: every new
// particle touches two particles already placed (so it bonds to them, and through them to
// the wall), clears all others, and lies inside the innermost ring. Of the open positions the
// one nearest the wall is taken first (ties by angle), so the fill grows inward layer by
// layer. Positions wait in a priority queue and are checked again when they come up; a hash
// of 2r cells keeps each check local, so the fill costs n log n.
void fill_cavity(std::vector<Placed>& out, double r, double a, double b, int n_rings, int material,
                 int layer) {
  const double inner = n_rings > 0 ? ring_depth(r, n_rings - 1) : 0.0;
  const double ai = a - inner, bi = b - inner;
  if (ai <= 0 || bi <= 0) return;
  const double d = 2.0 * r;
  const auto level = [&](const Vec2& p) { return std::hypot(p.x() / ai, p.y() / bi); };
  neighbor::PlaneHash placed(d);       // every particle of the section
  neighbor::PlaneHash reach(2.0 * d);  // the same, for finding pairs that can share a touch
  for (const Placed& q : out)
    placed.insert(q.p), reach.insert(q.p);
  const auto is_clear = [&](const Vec2& p) { return !placed.has_within(p, d * (1.0 - 1e-9)); };

  struct Open {
    double level, angle;
    Vec2 p;
    bool operator<(const Open& o) const {
      return std::make_pair(level, -angle) < std::make_pair(o.level, -o.angle);
    }
  };
  std::priority_queue<Open> open;
  const auto touching = [&](const Vec2& u, const Vec2& v) {
    const Vec2 w = v - u;
    const double len = w.norm();
    if (len >= 2.0 * d || len < 1e-15) return;
    const Vec2 mid = 0.5 * (u + v), normal(-w.y() / len, w.x() / len);
    const double h = std::sqrt(d * d - 0.25 * len * len);
    for (const double side : {-1.0, 1.0}) {
      const Vec2 c = mid + side * h * normal;
      if (level(c) < 1.0 && is_clear(c)) open.push({level(c), std::atan2(c.y(), c.x()), c});
    }
  };
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i].ring == n_rings - 1)
      reach.any_near(out[i].p, [&](int j, const Vec2& q) {
        if (static_cast<std::size_t>(j) > i && out[j].ring == n_rings - 1) touching(out[i].p, q);
        return false;
      });
  while (!open.empty()) {
    const Vec2 c = open.top().p;
    open.pop();
    if (!is_clear(c)) continue;
    out.push_back({c, material, layer, -1});
    placed.insert(c);
    reach.insert(c);
    const int added = static_cast<int>(out.size()) - 1;
    reach.any_near(c, [&](int j, const Vec2& q) {
      if (j != added) touching(c, q);
      return false;
    });
  }
}

// The particles of one cross-section of a layer list at outline scale `scale`.
std::vector<Placed> section_template(Specimen& s, const std::vector<LayerSpec>& layers,
                                     std::optional<int> diaphragm, double scale) {
  const SpecimenSpec& spec = s.spec;
  const double r = spec.particle_radius;
  const double a = spec.outline.diameter_x * scale / 2;
  const double b = spec.outline.diameter_y * scale / 2;
  std::vector<std::pair<int, int>> rings;  // (material, layer) per ring, outside in
  for (const auto& l : layers) {
    const int id = layer_id(s.layer_names, l.name);
    for (int k = 0; k < l.rings; ++k)
      rings.emplace_back(l.material, id);
  }
  const int diaphragm_layer = diaphragm ? layer_id(s.layer_names, "diaphragm") : -1;
  if (diaphragm)
    while (ring_fits(spec.outline, scale, r, static_cast<int>(rings.size())))
      rings.emplace_back(*diaphragm, diaphragm_layer);
  std::vector<Placed> out;
  for (std::size_t k = 0; k < rings.size(); ++k)
    for (const Vec2& p : ring_centres(a, b, ring_depth(r, static_cast<int>(k)), r))
      out.push_back({p, rings[k].first, rings[k].second, static_cast<int>(k)});
  if (diaphragm)
    fill_cavity(out, r, a, b, static_cast<int>(rings.size()), *diaphragm, diaphragm_layer);
  return out;
}

void place_particles(Specimen& s) {
  const SpecimenSpec& spec = s.spec;
  const double r = spec.particle_radius;
  const double pitch = 2.0 * r;
  const double mass_factor = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  s.n_stations = static_cast<int>(std::floor(spec.length / pitch + 1e-9)) + 1;
  s.station_node.assign(s.n_stations, -1);
  for (const auto& l : spec.layers)
    layer_id(s.layer_names, l.name);
  // Templates are reused while the scale stays the same (always, without taper).
  std::map<int, std::pair<double, std::vector<Placed>>> cache;  // node (-1: internode)
  const auto section_at = [&](int node, double scale) -> const std::vector<Placed>& {
    auto& [cached_scale, placed] = cache[node];
    if (placed.empty() || cached_scale != scale) {
      cached_scale = scale;
      placed = node < 0 ? section_template(s, spec.layers, std::nullopt, scale)
                        : section_template(s, spec.nodes[node].layers, spec.nodes[node].diaphragm,
                                           scale);
    }
    return placed;
  };
  auto& ps = s.particles;
  // Columns sized once: every station as large as the largest section at the widest end.
  const double widest = std::max(1.0, spec.outline.end_scale);
  std::size_t largest = section_at(-1, widest).size();
  for (int n = 0; n < static_cast<int>(spec.nodes.size()); ++n)
    largest = std::max(largest, section_at(n, widest).size());
  ps.reserve(static_cast<std::size_t>(s.n_stations) * largest);
  for (int st = 0; st < s.n_stations; ++st) {
    const double z = s.station_z(st);
    for (std::size_t n = 0; n < spec.nodes.size(); ++n)
      if (std::abs(z - spec.nodes[n].position) <= spec.nodes[n].length / 2 + 1e-12)
        s.station_node[st] = static_cast<int>(n);
    const int node = s.station_node[st];
    const std::vector<Placed>& placed = section_at(node, spec.outline.scale_at(z, spec.length));
    const auto kind = node < 0 ? store::SectionKind::internode : store::SectionKind::node;
    const double bow = spec.outline.bow_at(z, spec.length);  // the whole section moves along x
    for (const Placed& q : placed) {
      ps.position.emplace_back(q.p.x() + bow, q.p.y(), z);
      ps.radius.push_back(r);
      ps.contact_radius.push_back(spec.contact_radius);
      ps.mass.push_back(spec.materials[q.material].density * mass_factor);
      ps.material.push_back(static_cast<std::uint16_t>(q.material));
      ps.layer.push_back(static_cast<std::uint16_t>(q.layer));
      ps.section.push_back(kind);
      ps.ring.push_back(static_cast<std::int16_t>(q.ring));
      ps.station.push_back(st);
    }
  }
}

BondFamily resolve_family(const SpecimenSpec& spec, int ma, int mb, int node) {
  BondFamily f;
  f.materials = {std::min(ma, mb), std::max(ma, mb)};
  f.node = node;
  BondValues v = spec.bonds;
  const std::string& na = spec.materials[f.materials[0]].name;
  const std::string& nb = spec.materials[f.materials[1]].name;
  f.name = std::min(na, nb) + "-" + std::max(na, nb);
  for (const auto& fam : spec.families)
    if (fam.materials == f.materials) v = v.merged(fam.values), f.name = fam.name;
  if (node >= 0) {
    v = v.merged(spec.nodes[node].bonds);
    f.name += "@node" + std::to_string(spec.nodes[node].index + 1);
  }
  f.normal_stiffness = *v.normal_stiffness;
  f.shear_stiffness = *v.shear_stiffness;
  f.critical_normal_stress = *v.critical_normal_stress;
  f.critical_shear_stress = *v.critical_shear_stress;
  f.radius = v.radius;
  f.disk_scale = v.disk_scale;
  return f;
}

void form_bonds(Specimen& s) {
  const auto& ps = s.particles;
  const SpecimenSpec& spec = s.spec;
  double cell = 0.0;
  for (double rc : ps.contact_radius)
    cell = std::max(cell, 2.0 * rc);
  const neighbor::CellGrid grid(ps.position, cell > 0 ? cell : 1.0);
  // Pairs closer than the sum of their contact radii; pairs that touch exactly, within
  // round-off, do not bond, so that r_c = r never bonds by accident of rounding.
  const auto pairs = grid.pairs([&](std::uint32_t a, std::uint32_t b) {
    return (ps.contact_radius[a] + ps.contact_radius[b]) * (1.0 - kBondTolerance);
  });

  std::map<std::tuple<int, int, int>, int> family_of;
  auto& bs = s.bonds;
  bs.resize(pairs.size());
  const double m = spec.scatter.strength_weibull_modulus;
  const double weibull_scale = m > 0 ? 1.0 / std::tgamma(1.0 + 1.0 / m) : 1.0;
  const double moisture_stiffness = spec.moisture.stiffness_factor();
  const double moisture_strength = spec.moisture.strength_factor();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [a, b] = pairs[k];
    const int ma = std::min(ps.material[a], ps.material[b]);
    const int mb = std::max(ps.material[a], ps.material[b]);
    const int na = s.station_node[ps.station[a]], nb = s.station_node[ps.station[b]];
    const int node = (na >= 0 && na == nb && !spec.nodes[na].bonds.empty()) ? na : -1;
    auto [it, added] = family_of.try_emplace({ma, mb, node}, static_cast<int>(s.families.size()));
    if (added) s.families.push_back(resolve_family(spec, ma, mb, node));
    const BondFamily& f = s.families[it->second];

    const base::Vec3 along = ps.position[b] - ps.position[a];
    const double w = AnisotropySpec::weight(along.z() / along.norm());
    double stiffness = moisture_stiffness * std::pow(spec.anisotropy.stiffness_ratio, w);
    double strength = moisture_strength * std::pow(spec.anisotropy.strength_ratio, w);
    if (spec.scatter.stiffness_range > 0)
      stiffness *= 1.0 + spec.scatter.stiffness_range *
                             (2.0 * scatter_uniform(spec.scatter.seed, k, 1) - 1.0);
    if (m > 0)
      strength *=
          weibull_scale * std::pow(-std::log1p(-scatter_uniform(spec.scatter.seed, k, 2)), 1.0 / m);
    bs.i[k] = a;
    bs.j[k] = b;
    bs.family[k] = static_cast<std::uint16_t>(it->second);
    bs.radius[k] = f.radius ? *f.radius : *f.disk_scale * std::min(ps.radius[a], ps.radius[b]);
    bs.normal_stiffness[k] = f.normal_stiffness * stiffness;
    bs.shear_stiffness[k] = f.shear_stiffness * stiffness;
    bs.critical_normal_stress[k] = f.critical_normal_stress * strength;
    bs.critical_shear_stress[k] = f.critical_shear_stress * strength;
    bs.status[k] = store::BondStatus::intact;
  }
}

// Millimetres for messages, with round-off below a nanometre shown as 0.
double rounded_mm(double metres) {
  return std::abs(metres) < 1e-12 ? 0.0 : metres * 1e3;
}

// Disjoint sets over particle ids (path halving).
int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x)
    x = parent[x] = parent[parent[x]];
  return x;
}

// A diaphragm must add particles to every station of its node, and each of them must be tied
// to the wall through bonds within its own cross-section.
void check_diaphragms(const Specimen& s) {
  const auto& ps = s.particles;
  const auto& bs = s.bonds;
  const auto diaphragm_layer =
      std::find(s.layer_names.begin(), s.layer_names.end(), "diaphragm") - s.layer_names.begin();
  std::vector<int> parent(ps.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t k = 0; k < bs.size(); ++k)
    if (ps.station[bs.i[k]] == ps.station[bs.j[k]])
      parent[find_root(parent, static_cast<int>(bs.i[k]))] =
          find_root(parent, static_cast<int>(bs.j[k]));
  std::vector<int> wall_root(s.n_stations, -1), n_diaphragm(s.n_stations, 0);
  for (std::size_t q = 0; q < ps.size(); ++q)
    if (ps.ring[q] == 0 && wall_root[ps.station[q]] < 0)
      wall_root[ps.station[q]] = find_root(parent, static_cast<int>(q));
  for (std::size_t q = 0; q < ps.size(); ++q) {
    if (ps.layer[q] != diaphragm_layer) continue;
    ++n_diaphragm[ps.station[q]];
    const NodeSpec& node = s.spec.nodes[s.station_node[ps.station[q]]];
    if (find_root(parent, static_cast<int>(q)) != wall_root[ps.station[q]])
      throw base::InputError(
          node.where, fmt::format("nodes[{}].diaphragm", node.index),
          fmt::format("the diaphragm particle at x = {:.3f} mm, y = {:.3f} mm, z = {:.3f} mm does "
                      "not bond to the wall (bonds form below {:g} mm between centres); "
                      "expected a cavity the diaphragm can close: change the node's rings, the "
                      "outline or the contact radius",
                      rounded_mm(ps.position[q].x()), rounded_mm(ps.position[q].y()),
                      rounded_mm(ps.position[q].z()), 2e3 * s.spec.contact_radius));
  }
  for (int st = 0; st < s.n_stations; ++st) {
    const int n = s.station_node[st];
    if (n >= 0 && s.spec.nodes[n].diaphragm && n_diaphragm[st] == 0)
      throw base::InputError(
          s.spec.nodes[n].where, fmt::format("nodes[{}].diaphragm", s.spec.nodes[n].index),
          fmt::format("the node's rings already close the cavity at z = {:.3g} mm: no diaphragm "
                      "particle fits; expected fewer node rings, or no 'diaphragm'",
                      s.station_z(st) * 1e3));
  }
}

}  // namespace

double scatter_uniform(std::uint64_t seed, std::uint64_t index, std::uint64_t stream) {
  const std::uint64_t x = base::splitmix64(base::splitmix64(seed ^ (stream << 56)) ^ index);
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

Specimen build(const SpecimenSpec& spec) {
  Specimen s;
  s.spec = spec;
  place_particles(s);
  if (s.particles.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("too many particles for 32-bit bond indices");
  form_bonds(s);
  check_diaphragms(s);
  if (s.bonds.size() == 0 && s.particles.size() > 1)
    s.spec.warnings.push_back(fmt::format(
        "{}: warning: the specimen has no bonds: neighbours are 2r = {:g} mm apart, bonds form "
        "below 2 r_c = {:g} mm; expected particle.contact_radius above particle.radius",
        spec.origin, 2e3 * spec.particle_radius, 2e3 * spec.contact_radius));
  return s;
}

}  // namespace stalk::specimen
