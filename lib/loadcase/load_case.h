// A load case: one laboratory test on one specimen (DESIGN §8). The four tests share the
// loading (speed, preload, stop rule, frame policy, outputs) and differ only in their fixtures
// and derived results, which the registry (registry.h) supplies.
//
// YAML (every key: docs/specimen-format.md, "Load-case files", generated from the schema):
//   name: shear-paper
//   test: shear                    # shear, bend, tension, compress
//   specimen: tomato_shear_80mm    # a file, or a built-in specimen
//   speed: 25 mm/min
//   preload: 0.2 N
//   fixture: {type: slotted, insert_thickness: 15 mm, edge_angle: 30 deg}
//   stop: {displacement: 8 mm, drop_to: 0.3}
//
// Geometry. The specimen's axis is z (from its first to its last particle); tools load it
// across along −y (shear, bend, radial compression) or along its axis (tension +z, axial
// compression −z). `position` is the loading point along the axis (default: mid-length).
// Every tool starts `gap` clear of the particles' surfaces and moves at `speed`; the curve's
// displacement is zero where the force first reaches the preload.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "base/vec3.h"
#include "config/document.h"
#include "config/schema.h"
#include "material/material.h"
#include "scene/scene.h"

namespace stalk::loadcase {

struct TestKind;

struct Fixture {
  std::string type;  ///< slotted, anvil, three_point, grips, platens, plates
  int material = 0;  ///< index into scene.materials
  // shear
  double insert_thickness = 0.0, edge_angle = 0.0, insert_height = 0.0, slot_width = 0.0;
  bool hold_down = false;  ///< slotted: clamps on the specimen either side of the slot
  // bend
  double span = 0.0, support_radius = 0.0, indenter_radius = 0.0;
  // tension
  double grip_length = 0.0;
  // the moving tool from a mesh file instead (in the tool's own frame, as the built-in shape)
  std::filesystem::path mesh;
  double mesh_scale = 1.0;
};

struct StopRule {
  double displacement = 0.0;  ///< m, the limit of the curve's displacement
  double drop_to = 0.0;       ///< stop once the force falls below this fraction of the peak
  double drop_after = 0.0;    ///< ... but only once the peak exceeds this force (N)
};

struct FramePolicy {
  double interval = 0.0;  ///< m of displacement between frames
  bool on_break = true;   ///< also a frame when bonds have broken since the last one
  int max = 200;          ///< cap on the number of frames
};

/// How the moving body loads the specimen.
struct Loading {
  enum class Body { tool, grip } body = Body::tool;
  int index = 0;                   ///< tool or grip index in the simulation
  base::Vec3 direction{0, -1, 0};  ///< unit direction of motion
};

/// The specimen's extent and the section the derived results use.
struct Geometry {
  base::Vec3 lower = base::Vec3::Zero(), upper = base::Vec3::Zero();  ///< of the spheres' surfaces
  double outer_diameter = 0.0;  ///< m, the outline's diameter (along x)
  double wall = 0.0;            ///< m, wall thickness of the model (rings · 2r)

  double length() const { return upper.z() - lower.z(); }  ///< m, along the axis
};

struct LoadCase {
  std::string name, description, origin;
  const TestKind* kind = nullptr;
  std::string specimen_name;
  scene::Scene scene;  ///< specimen, materials, settings; fixtures are added by place_fixtures
  std::vector<std::string> layer_names, family_names;
  double speed = 0.0;           ///< m/s
  double preload = 0.0;         ///< N
  double gap = 0.0;             ///< m, initial clearance of moving tools
  double position = 0.0;        ///< m along z; the loading point
  double curve_interval = 0.0;  ///< m of tool travel between curve rows
  double poisson_ratio = 0.2;
  double fit_low = 0.1, fit_high = 0.5;  ///< window of the stiffness fit, fractions of the peak
  Fixture fixture;
  StopRule stop;
  FramePolicy frames;
  Geometry geometry;
  Loading loading;
  bool default_gravity = true;  ///< no `gravity` given: 9.81 m/s² against the test's lift
  /// Where the keys that fixtures check came from (for messages raised when placing them).
  std::map<std::string, base::SourceLocation, std::less<>> where;

  /// InputError at `key` (its location when known, else the file).
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
};

const config::Schema& load_case_schema();

/// Overrides that reach past the load case: the specimen file it names, and the interaction
/// pairs of the material library (material::Library::interactions).
struct InputOverrides {
  std::vector<std::string> specimen;      ///< "bonds.normal_stiffness=1e10", as --set
  std::vector<std::string> interactions;  ///< "tomato_*.steel.restitution=0.3"
};

/// Reads, checks and places a load case: every error found before the first step (span longer
/// than the specimen, a blade outside it, zero speed, an unknown fixture) is an InputError.
/// `overrides` apply to the specimen file the load case names and to the interaction pairs.
LoadCase read_load_case(const config::Document& doc, const material::Library& library,
                        const InputOverrides& overrides = {});

/// The prefix of an override that reaches the specimen a load case names (one that reaches
/// the interaction pairs starts with material::kInteractionsPrefix).
inline constexpr std::string_view kSpecimenPrefix = "specimen.";

/// Splits --set assignments into those of the load case and those of its specimen and of the
/// interactions (given without their prefixes).
void split_overrides(const std::vector<std::string>& all, std::vector<std::string>& load_case,
                     InputOverrides& others);

/// The specimen's extent and nominal section from its particles.
Geometry measure(const scene::Scene& scene, double outer_diameter, double wall);

/// Adds the fixtures of the load case's test to its scene and sets `loading` (checks them
/// against the specimen first; InputError through `fail`). Called by read_load_case; call it
/// again after replacing the scene's particles.
void place_fixtures(LoadCase& lc);

}  // namespace stalk::loadcase
