// A scene for `stalk run`: particles (listed, or a specimen), bonds, tools, grips, initial
// velocities, the integration settings, a duration, and the time series to record. The
// verification cases of docs/verification.md are scenes too.
//
// YAML (every key: docs/scene-format.md, generated from scene_schema.cpp):
//   name: sphere-drop
//   duration: 2 ms
//   gravity: [0, 0, -9.81 m/s^2]
//   particles:
//     - {position: [0, 0, 1.5 mm], radius: 1 mm, material: tomato_bast, velocity: [0, 0, -1]}
//   tools:
//     - {name: floor, shape: plane, material: steel}
//   record:
//     interval: 10 us
//     series: [time, particle.0.position.z, tool.floor.force.z, energy.kinetic]
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/document.h"
#include "config/reader.h"
#include "config/schema.h"
#include "material/material.h"
#include "sim/settings.h"
#include "sim/simulation.h"
#include "specimen/specimen.h"

namespace stalk::scene {

using base::Vec3;

struct ToolSpec {
  std::string name;
  std::string shape;  ///< plane, box, cylinder, wedge, mesh
  int material = 0;   ///< index into Scene::materials
  Vec3 position = Vec3::Zero();
  Vec3 rotation_axis = Vec3::UnitZ();
  double rotation_angle = 0.0;  ///< rad
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  Vec3 half_extents = Vec3::Zero();   ///< box
  double radius = 0.0, length = 0.0;  ///< cylinder; wedge and prism length along z
  double thickness = 0.0, edge_angle = 0.0, height = 0.0;  ///< wedge
  std::filesystem::path file;                              ///< mesh
  double scale = 1.0;                                      ///< mesh: factor to metres
};

struct GripSpec {
  std::string name;
  int axis = 2;                 ///< 0 x, 1 y, 2 z
  std::optional<double> below;  ///< particles with coordinate < below ...
  std::optional<double> above;  ///< ... or > above
  Vec3 velocity = Vec3::Zero();
  bool holds_spin = true;
  std::vector<std::uint32_t> particles;  ///< resolved when read
};

/// One recorded quantity: its column name and how to read it.
struct Probe {
  std::string name;
  enum class Kind { time, step, energy, tool, grip, particle, bonds_broken, touching } kind;
  std::string field;   ///< energy term, or position/velocity/... of a tool, grip or particle
  int index = 0;       ///< tool, grip or particle index
  int component = -1;  ///< 0..2, or -1 for a scalar
};

struct Scene {
  std::string name, description;
  std::string origin;  ///< the file it came from
  double duration = 0.0;
  sim::Settings settings;
  std::vector<material::Material> materials;
  std::vector<material::InteractionPair> interactions;
  contact::DampingForm damping = contact::DampingForm::edem;
  store::ParticleStore particles;
  store::BondStore bonds;
  std::vector<Vec3> velocity, angular_velocity;
  std::vector<ToolSpec> tools;
  std::vector<GripSpec> grips;
  double record_interval = 0.0;
  std::vector<Probe> series;
  std::vector<std::string> warnings;
};

const config::Schema& scene_schema();

/// Reads and checks a scene: every error that can be found before the first step is an
/// InputError here (unknown material, empty grip zone, step above the stability limit, a
/// series that names no tool, ...).
Scene read_scene(const config::Document& doc, const material::Library& library);

/// Index in scene.materials of the material named by `key` of `r`, loaded on first use.
int material_index(Scene& scene, const material::Library& library, const config::Document& doc,
                   const config::Reader& r, const std::string& key);

/// Makes a built specimen the scene's particles, bonds and materials (its warnings join the
/// scene's), every particle moving at `velocity`. Its name tables are not kept.
void set_specimen(Scene& scene, specimen::Specimen&& specimen, const Vec3& velocity);

/// The specimen file named by key `specimen` of `r`: a file relative to `doc`'s folder, or a
/// built-in specimen (InputError naming both otherwise).
config::Document load_specimen(const config::Reader& r, const config::Document& doc);

/// Checks a scene assembled in code or read: every material pair that can meet has
/// interaction parameters, and the time step is below the bonds' stability limit (InputError at
/// `time_step`, or at `tools_key` for a tool's material); warns above the Rayleigh step.
void check_scene(Scene& scene, const config::Reader& r, std::string_view tools_key);

/// The simulation a scene describes, ready to run.
sim::Simulation make_simulation(const Scene& scene);

/// A `record.series` name checked against the scene (InputError at item `item`).
Probe parse_probe(const Scene& scene, const std::string& name, const config::Reader& record,
                  std::size_t item);

/// The value of a probe now; `energy` is the simulation's energy account now (evaluated once
/// per row by the caller, since it sums over every particle and bond).
double sample(const sim::Simulation& sim, const Probe& probe, const sim::Energy& energy);

}  // namespace stalk::scene
