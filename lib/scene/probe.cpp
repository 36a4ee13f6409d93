// Recorded quantities of a scene: parsing `record.series` names and sampling them.
#include <charconv>

#include <fmt/format.h>

#include "config/reader.h"
#include "scene/scene.h"

namespace stalk::scene {
namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= s.size(); ++k)
    if (k == s.size() || s[k] == '.') out.push_back(s.substr(start, k - start)), start = k + 1;
  return out;
}

int component_of(const std::string& c) {
  if (c == "x") return 0;
  if (c == "y") return 1;
  if (c == "z") return 2;
  return -2;
}

constexpr const char* kEnergyTerms[] = {"kinetic",   "bond_strain", "contact_strain", "potential",
                                        "tool_work", "grip_work",   "dissipated",     "balance"};

}  // namespace

Probe parse_probe(const Scene& s, const std::string& name, const config::Reader& record,
                  std::size_t item) {
  const auto bad = [&](const std::string& why) -> Probe {
    throw base::InputError(record.location_of("series"),
                           record.path_of("series") + "[" + std::to_string(item) + "]",
                           "'" + name + "': " + why);
  };
  const auto parts = split(name);
  Probe p{name, Probe::Kind::time, "", 0, -1};
  if (name == "time") return p;
  if (name == "step") return p.kind = Probe::Kind::step, p;
  if (name == "bonds.broken") return p.kind = Probe::Kind::bonds_broken, p;
  if (name == "contacts.touching") return p.kind = Probe::Kind::touching, p;
  if (parts[0] == "energy" && parts.size() == 2) {
    for (const char* t : kEnergyTerms)
      if (parts[1] == t) return p.kind = Probe::Kind::energy, p.field = t, p;
    return bad(
        "expected an energy term: kinetic, bond_strain, contact_strain, potential, "
        "tool_work, grip_work, dissipated or balance");
  }
  const auto vector_field = [&](std::initializer_list<const char*> vectors,
                                std::initializer_list<const char*> scalars) {
    const std::string& f = parts.size() > 2 ? parts[2] : std::string();
    for (const char* v : scalars)
      if (f == v && parts.size() == 3) return p.field = f, true;
    for (const char* v : vectors)
      if (f == v && parts.size() == 4 && component_of(parts[3]) >= 0)
        return p.field = f, p.component = component_of(parts[3]), true;
    return false;
  };
  if (parts[0] == "tool" || parts[0] == "grip") {
    const bool is_tool = parts[0] == "tool";
    p.kind = is_tool ? Probe::Kind::tool : Probe::Kind::grip;
    p.index = -1;
    const std::string who = parts.size() > 1 ? parts[1] : "";
    if (is_tool) {
      for (std::size_t k = 0; k < s.tools.size(); ++k)
        if (s.tools[k].name == who) p.index = static_cast<int>(k);
    } else {
      for (std::size_t k = 0; k < s.grips.size(); ++k)
        if (s.grips[k].name == who) p.index = static_cast<int>(k);
    }
    if (p.index < 0) {
      std::string names;
      if (is_tool)
        for (const auto& t : s.tools)
          names += (names.empty() ? "" : ", ") + t.name;
      else
        for (const auto& g : s.grips)
          names += (names.empty() ? "" : ", ") + g.name;
      return bad(fmt::format("no {} named '{}' (the scene has: {})", parts[0], who,
                             names.empty() ? "none" : names));
    }
    const bool ok =
        is_tool ? vector_field({"force", "torque", "position", "velocity"}, {"work", "contacts"})
                : vector_field({"reaction", "velocity"}, {"work"});
    if (!ok)
      return bad(is_tool ? "expected tool.NAME.force|torque|position|velocity.x|y|z, or "
                           "tool.NAME.work|contacts"
                         : "expected grip.NAME.reaction|velocity.x|y|z, or grip.NAME.work");
    return p;
  }
  if (parts[0] == "particle" && parts.size() >= 2) {
    p.kind = Probe::Kind::particle;
    int index = -1;
    const auto [end, ec] =
        std::from_chars(parts[1].data(), parts[1].data() + parts[1].size(), index);
    if (ec != std::errc() || end != parts[1].data() + parts[1].size() || index < 0 ||
        static_cast<std::size_t>(index) >= s.particles.size())
      return bad(fmt::format("expected a particle index below {}", s.particles.size()));
    p.index = index;
    if (!vector_field({"position", "velocity", "angular_velocity", "force", "torque"}, {}))
      return bad("expected particle.INDEX.position|velocity|angular_velocity|force|torque.x|y|z");
    return p;
  }
  return bad(
      "unknown series; expected time, step, bonds.broken, contacts.touching, "
      "energy.TERM, tool.NAME.FIELD, grip.NAME.FIELD or particle.INDEX.FIELD");
}

double sample(const sim::Simulation& sim, const Probe& p, const sim::Energy& e) {
  const auto pick = [&](const Vec3& v) { return v[p.component]; };
  switch (p.kind) {
    case Probe::Kind::time:
      return sim.time();
    case Probe::Kind::step:
      return static_cast<double>(sim.step_count());
    case Probe::Kind::bonds_broken:
      return static_cast<double>(sim.n_broken_bonds());
    case Probe::Kind::touching:
      return static_cast<double>(sim.n_touching());
    case Probe::Kind::energy: {
      if (p.field == "kinetic") return e.kinetic;
      if (p.field == "bond_strain") return e.bond_strain;
      if (p.field == "contact_strain") return e.contact_strain;
      if (p.field == "potential") return e.potential;
      if (p.field == "tool_work") return e.tool_work;
      if (p.field == "grip_work") return e.grip_work;
      if (p.field == "dissipated") return e.dissipated();
      return e.balance();
    }
    case Probe::Kind::tool: {
      const tool::Tool& t = sim.tools()[static_cast<std::size_t>(p.index)];
      if (p.field == "force") return pick(t.sensor().force);
      if (p.field == "torque") return pick(t.sensor().torque);
      if (p.field == "position") return pick(t.position());
      if (p.field == "velocity") return pick(t.motion().velocity);
      if (p.field == "work") return t.sensor().work;
      return t.sensor().n_contacts;
    }
    case Probe::Kind::grip: {
      const sim::Grip& g = sim.grips()[static_cast<std::size_t>(p.index)];
      if (p.field == "reaction") return pick(g.reaction);
      if (p.field == "velocity") return pick(g.velocity);
      return g.work;
    }
    case Probe::Kind::particle: {
      const auto k = static_cast<std::size_t>(p.index);
      if (p.field == "position") return pick(sim.particles().position[k]);
      if (p.field == "velocity") return pick(sim.motion().velocity[k]);
      if (p.field == "angular_velocity") return pick(sim.motion().angular_velocity[k]);
      if (p.field == "force") return pick(sim.motion().force[k]);
      return pick(sim.motion().torque[k]);
    }
  }
  return 0.0;
}

}  // namespace stalk::scene
