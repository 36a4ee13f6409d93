#include "specimen/specimen_spec.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "config/reader.h"

namespace stalk::specimen {
namespace {

std::string mm(double metres) {
  return fmt::format("{:g} mm", metres * 1e3);
}

BondValues read_bond_values(const config::Reader& r) {
  BondValues v;
  v.normal_stiffness = r.maybe_number("normal_stiffness");
  v.shear_stiffness = r.maybe_number("shear_stiffness");
  v.critical_normal_stress = r.maybe_number("critical_normal_stress");
  v.critical_shear_stress = r.maybe_number("critical_shear_stress");
  v.radius = r.maybe_number("radius");
  v.disk_scale = r.maybe_number("disk_scale");
  if (v.radius && v.disk_scale) r.fail("disk_scale", "give either radius or disk_scale, not both");
  return v;
}

// Materials in order of first use; loads each once.
class MaterialTable {
 public:
  MaterialTable(const config::Document& doc, const material::Library& library,
                std::vector<material::Material>& out)
      : doc_(doc), library_(library), out_(out) {}

  int index(const std::string& name, const config::Reader& r, const std::string& key) {
    for (std::size_t k = 0; k < out_.size(); ++k)
      if (out_[k].name == name) return static_cast<int>(k);
    out_.push_back(library_.material(name, doc_.folder(), r.location_of(key), r.path_of(key)));
    return static_cast<int>(out_.size()) - 1;
  }
  const std::string& name(int index) const { return out_[index].name; }

 private:
  const config::Document& doc_;
  const material::Library& library_;
  std::vector<material::Material>& out_;
};

// Layer names label one material each, across the internode and every node.
using LayerMaterials = std::map<std::string, int>;

std::vector<LayerSpec> read_layers(const config::Reader& parent, const std::string& key,
                                   MaterialTable& materials, LayerMaterials& named) {
  std::vector<LayerSpec> layers;
  for (const auto& l : parent.list(key)) {
    LayerSpec s;
    const std::string material = l.text("material");
    s.material = materials.index(material, l, "material");
    s.rings = static_cast<int>(l.integer("rings"));
    s.name = l.maybe_text("name").value_or(material);
    if (s.name == "diaphragm")
      l.fail(l.has("name") ? "name" : "material",
             "the layer name 'diaphragm' is reserved for a node's filled cavity");
    const auto [it, added] = named.try_emplace(s.name, s.material);
    if (!added && it->second != s.material)
      l.fail(l.has("name") ? "name" : "material",
             fmt::format("layer '{}' is {} elsewhere, found {}: one layer name, one material",
                         s.name, materials.name(it->second), material));
    layers.push_back(s);
  }
  if (layers.empty()) parent.fail(key, "expected at least one layer, found an empty list");
  return layers;
}

// The wall's rings must fit inside the outline wherever the layer list is used.
void check_rings_fit(const config::Reader& where, const std::string& key,
                     const std::vector<LayerSpec>& layers, const SpecimenSpec& spec,
                     double min_scale) {
  int rings = 0;
  for (const auto& l : layers)
    rings += l.rings;
  const double r = spec.particle_radius;
  if (ring_fits(spec.outline, min_scale, r, rings - 1)) return;
  const int fit = max_rings(spec.outline, min_scale, r);
  const std::string outline =
      spec.outline.shape == Shape::circle
          ? "a diameter of " + mm(spec.outline.diameter_x * min_scale)
          : fmt::format("an ellipse of {} by {}", mm(spec.outline.diameter_x * min_scale),
                        mm(spec.outline.diameter_y * min_scale));
  const std::string taper = min_scale < 1.0 ? " where the taper narrows it" : "";
  const auto count = [](int n) { return fmt::format("{} ring{}", n, n == 1 ? "" : "s"); };
  if (fit == 0)
    where.fail(key, fmt::format("not even one ring of radius {} fits inside {}{} (found {})", mm(r),
                                outline, taper, count(rings)));
  where.fail(key,
             fmt::format("expected at most {} of radius {} inside {}{}, found {} (wall {} "
                         "thick)",
                         count(fit), mm(r), outline, taper, count(rings), mm(2.0 * r * rings)));
}

void read_outline(const config::Reader& o, SpecimenSpec& spec) {
  spec.outline.shape = o.text("shape") == "ellipse" ? Shape::ellipse : Shape::circle;
  spec.outline.end_scale = o.number("end_scale");
  spec.outline.bow = o.number("bow");
  if (spec.outline.bow > spec.length / 10)
    o.fail("bow", fmt::format("expected a bow of at most length / 10 = {} (a crooked stalk, not "
                              "a bent one), found {}",
                              mm(spec.length / 10), mm(spec.outline.bow)));
  // Consecutive stations (2r apart along z) are offset by at most e π 2r / L along x; their
  // axial neighbours stay bonded while √((2r)² + Δx²) < 2 r_c (theory §2); r_c is taken a
  // millionth short, so that the bound keeps clear of the builder's bond tolerance.
  const double r = spec.particle_radius, rc = spec.contact_radius * (1 - 1e-6);
  if (rc > r) {
    const double largest = spec.length * std::sqrt(rc * rc - r * r) / (std::numbers::pi * r);
    if (spec.outline.bow > largest)
      o.fail("bow", fmt::format("expected a bow of at most {} for particles of radius {} and "
                                "contact radius {} (beyond it the axial neighbours of "
                                "consecutive stations no longer bond), found {}",
                                mm(largest), mm(r), mm(spec.contact_radius), mm(spec.outline.bow)));
  }
  if (spec.outline.shape == Shape::circle) {
    for (const char* k : {"diameter_x", "diameter_y"})
      if (o.has(k))
        o.fail(k,
               "a circle takes 'diameter'; diameter_x and diameter_y are for "
               "shape: ellipse");
    if (!o.has("diameter")) o.fail("", "a circle needs 'diameter' (expected a length > 0 m)");
    spec.outline.diameter_x = spec.outline.diameter_y = o.number("diameter");
  } else {
    if (o.has("diameter")) o.fail("diameter", "an ellipse takes diameter_x and diameter_y");
    if (!o.has("diameter_x") || !o.has("diameter_y"))
      o.fail("", "an ellipse needs both 'diameter_x' and 'diameter_y'");
    spec.outline.diameter_x = o.number("diameter_x");
    spec.outline.diameter_y = o.number("diameter_y");
  }
}

void read_nodes(const config::Reader& root, SpecimenSpec& spec, MaterialTable& materials,
                LayerMaterials& named) {
  const auto readers = root.list("nodes");
  std::vector<std::size_t> order(readers.size());
  for (std::size_t k = 0; k < readers.size(); ++k) {
    const auto& n = readers[k];
    NodeSpec s;
    s.index = static_cast<int>(k);
    s.where = n.location();
    s.position = n.number("position");
    s.length = n.number("length");
    const double lo = s.position - s.length / 2, hi = s.position + s.length / 2;
    if (lo < -1e-12 || hi > spec.length + 1e-12)
      n.fail("position", fmt::format("node outside the specimen: it spans z = {} to {}, "
                                     "expected within 0 to {}",
                                     mm(lo), mm(hi), mm(spec.length)));
    const double pitch = 2.0 * spec.particle_radius;
    const double first = std::ceil((lo - 1e-12) / pitch) * pitch;
    if (first > hi + 1e-12)
      n.fail("length", fmt::format("the node holds no cross-section: sections are {} apart, "
                                   "expected a node length of at least that",
                                   mm(pitch)));
    s.layers = read_layers(n, "layers", materials, named);
    if (auto d = n.maybe_text("diaphragm")) {
      s.diaphragm = materials.index(*d, n, "diaphragm");
      s.where = n.location_of("diaphragm");
      // The front fill costs the square of the particles it places.
      const double r = spec.particle_radius;
      const double cavity = spec.outline.diameter_x * spec.outline.diameter_y / (4 * r * r) *
                            std::pow(std::max(1.0, spec.outline.end_scale), 2);
      if (cavity > kMaxCavityParticles)
        n.fail("diaphragm", fmt::format("the cavity would take about {:.0f} diaphragm particles; "
                                        "expected at most {:.0f}",
                                        cavity, kMaxCavityParticles));
    }
    s.bonds = read_bond_values(n.map("bonds"));
    const double scale =
        std::min(spec.outline.scale_at(lo, spec.length), spec.outline.scale_at(hi, spec.length));
    check_rings_fit(n, "layers", s.layers, spec, scale);
    spec.nodes.push_back(std::move(s));
    order[k] = k;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return spec.nodes[a].position < spec.nodes[b].position;
  });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const NodeSpec& a = spec.nodes[order[k - 1]];
    const NodeSpec& b = spec.nodes[order[k]];
    if (a.position + a.length / 2 > b.position - b.length / 2 - 1e-12)
      readers[order[k]].fail(
          "position", fmt::format("overlapping nodes: this node spans z = {} to {}, the "
                                  "node at {} reaches {}",
                                  mm(b.position - b.length / 2), mm(b.position + b.length / 2),
                                  mm(a.position), mm(a.position + a.length / 2)));
  }
  std::vector<NodeSpec> sorted;
  sorted.reserve(order.size());
  for (std::size_t k : order)
    sorted.push_back(spec.nodes[k]);
  spec.nodes = std::move(sorted);
}

void read_bonds(const config::Reader& b, SpecimenSpec& spec, MaterialTable& materials,
                const std::vector<bool>& in_layers) {
  spec.bonds = read_bond_values(b);
  if (!spec.bonds.radius && !spec.bonds.disk_scale)
    b.fail("", "the bond defaults need 'radius' (absolute) or 'disk_scale'");
  for (const auto& f : b.list("families")) {
    const auto names = f.text_list("materials");
    if (names.size() != 2)
      f.fail("materials", fmt::format("expected two material names, found {}", names.size()));
    FamilySpec s;
    const int a = materials.index(names[0], f, "materials");
    const int c = materials.index(names[1], f, "materials");
    for (int m : {a, c})
      if (m >= static_cast<int>(in_layers.size()) || !in_layers[m]) {
        spec.warnings.push_back(f.location_of("materials").str() + ": warning: '" +
                                f.path_of("materials") +
                                "': no bond of this family can form: "
                                "material '" +
                                materials.name(m) + "' is in no layer");
        break;
      }
    s.materials = {std::min(a, c), std::max(a, c)};
    s.name = f.maybe_text("name").value_or(std::min(names[0], names[1]) + "-" +
                                           std::max(names[0], names[1]));
    if (s.name.find('@') != std::string::npos)
      f.fail("name", "'@' is reserved for node families (<family>@node<N>)");
    s.values = read_bond_values(f);
    for (const auto& other : spec.families)
      if (other.materials == s.materials)
        f.fail("materials", "this pair of materials already has a family ('" + other.name + "')");
    spec.families.push_back(std::move(s));
  }
  // Every pair of materials takes a family name; two pairs must not share one.
  std::map<std::string, std::array<int, 2>> names;
  for (int i = 0; i < static_cast<int>(spec.materials.size()); ++i)
    for (int j = i; j < static_cast<int>(spec.materials.size()); ++j) {
      std::string name = std::min(spec.materials[i].name, spec.materials[j].name) + "-" +
                         std::max(spec.materials[i].name, spec.materials[j].name);
      std::size_t listed = spec.families.size();
      for (std::size_t k = 0; k < spec.families.size(); ++k)
        if (spec.families[k].materials == std::array<int, 2>{i, j})
          name = spec.families[k].name, listed = k;
      const auto [it, added] = names.try_emplace(name, std::array<int, 2>{i, j});
      if (!added && listed < spec.families.size())
        b.list("families")[listed].fail(
            "name", fmt::format("two pairs of materials would share the family name '{}' ({}-{} "
                                "and {}-{}); expected one name per pair",
                                name, spec.materials[it->second[0]].name,
                                spec.materials[it->second[1]].name, spec.materials[i].name,
                                spec.materials[j].name));
      if (!added)
        b.fail("", fmt::format("two pairs of materials would share the family name '{}' ({}-{} and "
                               "{}-{}); expected one name per pair",
                               name, spec.materials[it->second[0]].name,
                               spec.materials[it->second[1]].name, spec.materials[i].name,
                               spec.materials[j].name));
    }
  const auto sc = b.map("scatter");
  spec.scatter.stiffness_range = sc.number("stiffness_range");
  spec.scatter.strength_weibull_modulus = sc.number("strength_weibull_modulus");
  spec.scatter.seed = static_cast<std::uint64_t>(sc.integer("seed"));
  const auto an = b.map("anisotropy");
  spec.anisotropy.stiffness_ratio = an.number("stiffness_ratio");
  spec.anisotropy.strength_ratio = an.number("strength_ratio");
  const double m = spec.scatter.strength_weibull_modulus;
  if (m > 0 && m < 0.5)
    sc.fail("strength_weibull_modulus",
            fmt::format("expected 0 (no scatter) or a Weibull modulus >= 0.5, found {:g}", m));
}

// Refuses specimens too large to build, before any memory is spent on them.
void check_size(const config::Reader& root, const SpecimenSpec& spec) {
  const double r = spec.particle_radius;
  const double stations = std::floor(spec.length / (2.0 * r) + 1e-9) + 1.0;  // as the builder
  const double scale = std::max(1.0, spec.outline.end_scale);
  auto rings = [](const std::vector<LayerSpec>& layers) {
    int n = 0;
    for (const auto& l : layers)
      n += l.rings;
    return n;
  };
  double per_section = section_particle_bound(spec.outline, scale, r, rings(spec.layers), false);
  for (const auto& n : spec.nodes)
    per_section = std::max(
        per_section,
        section_particle_bound(spec.outline, scale, r, rings(n.layers), n.diaphragm.has_value()));
  const double bound = stations * per_section;
  if (bound > kMaxParticles)
    root.fail("length",
              fmt::format("the specimen would hold up to {:.3g} particles ({:.0f} "
                          "sections of up to {:.0f}); expected at most {:.3g}: shorten it, "
                          "enlarge particle.radius or shrink the outline",
                          bound, stations, per_section, kMaxParticles));
}

}  // namespace

BondValues BondValues::merged(const BondValues& over) const {
  BondValues v = *this;
  if (over.normal_stiffness) v.normal_stiffness = over.normal_stiffness;
  if (over.shear_stiffness) v.shear_stiffness = over.shear_stiffness;
  if (over.critical_normal_stress) v.critical_normal_stress = over.critical_normal_stress;
  if (over.critical_shear_stress) v.critical_shear_stress = over.critical_shear_stress;
  if (over.radius || over.disk_scale) {
    v.radius = over.radius;
    v.disk_scale = over.disk_scale;
  }
  return v;
}

bool BondValues::empty() const {
  return !normal_stiffness && !shear_stiffness && !critical_normal_stress &&
         !critical_shear_stress && !radius && !disk_scale;
}

int SpecimenSpec::material_index(const std::string& n) const {
  for (std::size_t k = 0; k < materials.size(); ++k)
    if (materials[k].name == n) return static_cast<int>(k);
  return -1;
}

double min_curvature_radius(const OutlineSpec& outline, double scale) {
  const double a = std::max(outline.diameter_x, outline.diameter_y) * scale / 2;
  const double b = std::min(outline.diameter_x, outline.diameter_y) * scale / 2;
  return b * b / a;
}

bool ring_fits(const OutlineSpec& outline, double scale, double r, int k) {
  const double b = std::min(outline.diameter_x, outline.diameter_y) * scale / 2;
  const double d = ring_depth(r, k);
  constexpr double kTol = 1e-12;
  if (outline.shape == Shape::circle || outline.diameter_x == outline.diameter_y)
    return d + r <= b * (1.0 + kTol);
  return d < min_curvature_radius(outline, scale) * (1.0 - kTol) && d + r <= b * (1.0 + kTol);
}

int max_rings(const OutlineSpec& outline, double scale, double r) {
  int k = 0;
  while (ring_fits(outline, scale, r, k))
    ++k;
  return k;
}

double section_particle_bound(const OutlineSpec& outline, double scale, double r, int n_rings,
                              bool is_filled) {
  const double a = outline.diameter_x * scale / 2, b = outline.diameter_y * scale / 2;
  double n = 0.0;
  const int rings = is_filled ? std::max(n_rings, max_rings(outline, scale, r)) : n_rings;
  for (int k = 0; k < rings; ++k) {
    // Ramanujan's perimeter of the ellipse through the ring centres, over the spacing 2r.
    const double p = a - ring_depth(r, k), q = b - ring_depth(r, k);
    const double h = std::pow((p - q) / (p + q), 2);
    n += std::numbers::pi * (p + q) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h))) / (2 * r) + 1;
  }
  if (is_filled) n += (a / r + 1) * (b / r + 1);  // the cavity lattice, generously
  return n;
}

SpecimenSpec read_spec(const config::Document& doc, const material::Library& library) {
  const config::Reader root(doc, specimen_schema());
  SpecimenSpec spec;
  spec.origin = doc.name();
  spec.name = root.text("name");
  spec.description = root.text("description");
  spec.length = root.number("length");
  const auto particle = root.map("particle");
  spec.particle_radius = particle.number("radius");
  spec.contact_radius = particle.maybe_number("contact_radius").value_or(spec.particle_radius);
  if (spec.contact_radius < spec.particle_radius || spec.contact_radius > 2 * spec.particle_radius)
    particle.fail("contact_radius",
                  fmt::format("expected a contact radius from the physical radius {} to twice "
                              "it, found {}",
                              mm(spec.particle_radius), mm(spec.contact_radius)));
  read_outline(root.map("outline"), spec);
  MaterialTable materials(doc, library, spec.materials);
  LayerMaterials named;
  spec.layers = read_layers(root, "layers", materials, named);
  check_rings_fit(root, "layers", spec.layers, spec, std::min(1.0, spec.outline.end_scale));
  read_nodes(root, spec, materials, named);
  std::vector<bool> in_layers(spec.materials.size(), false);
  for (const auto& l : spec.layers)
    in_layers[l.material] = true;
  for (const auto& n : spec.nodes) {
    for (const auto& l : n.layers)
      in_layers[l.material] = true;
    if (n.diaphragm) in_layers[*n.diaphragm] = true;
  }
  read_bonds(root.map("bonds"), spec, materials, in_layers);
  if (root.has("moisture")) {
    const auto mo = root.map("moisture");
    MoistureSpec& m = spec.moisture;
    m.given = true;
    m.content = mo.number("content");
    m.reference = mo.maybe_number("reference").value_or(m.content);
    m.stiffness_sensitivity = mo.number("stiffness_sensitivity");
    m.strength_sensitivity = mo.number("strength_sensitivity");
  }
  check_size(root, spec);
  return spec;
}

}  // namespace stalk::specimen
