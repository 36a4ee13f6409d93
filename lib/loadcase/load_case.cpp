#include "loadcase/load_case.h"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "config/reader.h"
#include "loadcase/registry.h"
#include "scene/settings_schema.h"
#include "specimen/specimen.h"
#include "specimen/specimen_spec.h"

namespace stalk::loadcase {
namespace {

/// Records where a key of `r` is, under `path` (for checks made when fixtures are placed).
void remember(LoadCase& lc, const config::Reader& r, std::string_view key) {
  lc.where[r.path_of(key)] = r.location_of(key);
}

void read_fixture(LoadCase& lc, const config::Reader& root, const config::Document& doc,
                  const material::Library& library) {
  const config::Reader f = root.map("fixture");
  Fixture& fx = lc.fixture;
  fx.type = f.maybe_text("type").value_or(lc.kind->fixtures.front());
  if (std::find(lc.kind->fixtures.begin(), lc.kind->fixtures.end(), fx.type) ==
      lc.kind->fixtures.end()) {
    std::string names;
    for (const auto& n : lc.kind->fixtures)
      names += (names.empty() ? "" : ", ") + n;
    f.fail("type", fmt::format("expected a fixture of the {} test ({}), found '{}'", lc.kind->name,
                               names, fx.type));
  }
  fx.material = scene::material_index(lc.scene, library, doc, f, "material");
  fx.insert_thickness = f.number("insert_thickness");
  fx.edge_angle = f.number("edge_angle");
  fx.insert_height = f.number("insert_height");
  fx.slot_width = f.maybe_number("slot_width").value_or(fx.insert_thickness + 1e-3);
  fx.hold_down = f.boolean("hold_down");
  fx.support_radius = f.number("support_radius");
  fx.indenter_radius = f.number("indenter_radius");
  fx.span = f.maybe_number("span").value_or(0.0);
  fx.grip_length = f.number("grip_length");
  if (f.has("mesh")) {
    fx.mesh = doc.folder() / f.text("mesh");
    if (!std::filesystem::is_regular_file(fx.mesh))
      f.fail("mesh", "expected a mesh file, found nothing at " + fx.mesh.string());
  }
  fx.mesh_scale = f.number("mesh_scale");
  for (const char* key : {"type", "insert_thickness", "insert_height", "slot_width", "span",
                          "support_radius", "indenter_radius", "grip_length", "mesh"})
    remember(lc, f, key);
}

}  // namespace

void LoadCase::fail(std::string_view key, const std::string& message) const {
  const auto it = where.find(key);
  throw base::InputError(it != where.end() ? it->second : base::SourceLocation{origin},
                         std::string(key), message);
}

Geometry measure(const scene::Scene& scene, double outer_diameter, double wall) {
  Geometry g;
  const double inf = std::numeric_limits<double>::infinity();
  g.lower = base::Vec3::Constant(inf), g.upper = base::Vec3::Constant(-inf);
  const auto& p = scene.particles;
  for (std::size_t k = 0; k < p.size(); ++k) {
    g.lower = g.lower.cwiseMin(p.position[k] - base::Vec3::Constant(p.radius[k]));
    g.upper = g.upper.cwiseMax(p.position[k] + base::Vec3::Constant(p.radius[k]));
  }
  g.outer_diameter = outer_diameter, g.wall = wall;
  return g;
}

void split_overrides(const std::vector<std::string>& all, std::vector<std::string>& load_case,
                     InputOverrides& others) {
  for (const std::string& o : all)
    if (o.starts_with(kSpecimenPrefix))
      others.specimen.push_back(o.substr(kSpecimenPrefix.size()));
    else if (o.starts_with(material::kInteractionsPrefix))
      others.interactions.push_back(o.substr(material::kInteractionsPrefix.size()));
    else
      load_case.push_back(o);
}

LoadCase read_load_case(const config::Document& doc, const material::Library& library,
                        const InputOverrides& overrides) {
  const config::Reader r(doc, load_case_schema());
  LoadCase lc;
  lc.name = r.text("name");
  lc.description = r.maybe_text("description").value_or("");
  lc.origin = doc.name();
  lc.kind = find_test(r.text("test"));
  lc.where[""] = r.location();

  scene::Scene& s = lc.scene;
  s.name = lc.name, s.origin = doc.name();
  s.settings = scene::read_settings(r);
  s.damping = scene::read_damping_form(r);
  lc.default_gravity = !r.has("gravity");
  lc.specimen_name = r.text("specimen");
  config::Document specimen_doc = scene::load_specimen(r, doc);
  for (const std::string& o : overrides.specimen)
    specimen_doc.apply_override(o);
  specimen::Specimen sp = specimen::build(specimen::read_spec(specimen_doc, library));
  lc.layer_names = sp.layer_names;
  for (const auto& f : sp.families)
    lc.family_names.push_back(f.name);
  int rings = 0;
  for (const auto& l : sp.spec.layers)
    rings += l.rings;
  const double diameter = sp.spec.outline.diameter_x, wall = 2.0 * sp.spec.particle_radius * rings;
  scene::set_specimen(s, std::move(sp), base::Vec3::Zero());
  lc.geometry = measure(s, diameter, wall);

  lc.speed = r.number("speed");
  lc.preload = r.number("preload");
  lc.gap = r.number("gap");
  lc.position =
      r.maybe_number("position").value_or(0.5 * (lc.geometry.lower.z() + lc.geometry.upper.z()));
  lc.poisson_ratio = r.number("poisson_ratio");
  const config::Reader fit = r.map("fit");
  lc.fit_low = fit.number("low"), lc.fit_high = fit.number("high");
  if (lc.fit_low >= lc.fit_high)
    fit.fail("high", fmt::format("expected more than fit.low = {:g}", lc.fit_low));
  read_fixture(lc, r, doc, library);

  const config::Reader stop = r.map("stop");
  lc.stop.displacement = stop.maybe_number("displacement").value_or(0.0);  // 0: the test's
  lc.stop.drop_to = stop.number("drop_to");
  lc.stop.drop_after = stop.maybe_number("drop_after").value_or(10.0 * lc.preload);
  const config::Reader frames = r.map("frames");
  lc.frames.interval = frames.maybe_number("interval").value_or(0.0);
  lc.frames.on_break = frames.boolean("on_break");
  lc.frames.max = static_cast<int>(frames.integer("max"));
  lc.curve_interval = r.maybe_number("curve_interval").value_or(0.0);
  remember(lc, r, "position");
  remember(lc, r, "gap");
  remember(lc, r, "test");

  place_fixtures(lc);
  s.interactions = library.interactions(doc.folder(), overrides.interactions);
  scene::check_scene(s, r, "fixture");
  return lc;
}

void place_fixtures(LoadCase& lc) {
  scene::Scene& s = lc.scene;
  s.tools.clear(), s.grips.clear();
  lc.kind->place(lc);
  // The specimen stands as in the testing machine: an axial test loads along z.
  if (lc.default_gravity)
    s.settings.gravity =
        lc.loading.direction.z() != 0 ? base::Vec3(0, 0, -9.81) : base::Vec3(0, -9.81, 0);
  if (lc.stop.displacement <= 0) lc.fail("stop.displacement", "expected a positive limit");
  if (lc.frames.interval <= 0) lc.frames.interval = lc.stop.displacement / 20.0;
  if (lc.curve_interval <= 0) lc.curve_interval = lc.stop.displacement / 2000.0;
}

}  // namespace stalk::loadcase
