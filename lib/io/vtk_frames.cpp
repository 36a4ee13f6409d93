#include "io/vtk_frames.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>

#include "io/atomic_file.h"
#include "io/vtk_poly.h"

namespace stalk::io {
namespace {

using base::Vec3;

constexpr const char* kKinds[] = {"particles", "bonds", "tools"};

std::string frame_file(const char* kind, int frame) {
  return fmt::format("frames/{}_{:05d}.vtp", kind, frame);
}

void add_frame_fields(vtkPolyData* poly, int frame, double time, double displacement,
                      std::string_view reason) {
  auto* field = poly->GetFieldData();
  add_field_value(field, "TimeValue", time);
  add_field_value(field, "tool_displacement", displacement);
  add_field_value(field, "frame", frame);
  add_names(field, "frame_reason", {std::string(reason)});
}

/// Where a plane is cut off for drawing, in the world: the centroid of the particles and
/// 1.5 × the diagonal of the spheres' bounding box as the side of the square.
tool::DrawWindow world_window(const store::ParticleStore& ps) {
  tool::DrawWindow w;
  if (ps.size() == 0) return w;
  Vec3 lower = ps.position[0], upper = ps.position[0], sum = Vec3::Zero();
  for (std::size_t k = 0; k < ps.size(); ++k) {
    lower = lower.cwiseMin(ps.position[k] - Vec3::Constant(ps.radius[k]));
    upper = upper.cwiseMax(ps.position[k] + Vec3::Constant(ps.radius[k]));
    sum += ps.position[k];
  }
  w.centre = sum / static_cast<double>(ps.size());
  w.half_size = 0.75 * (upper - lower).norm();
  return w;
}

vtkSmartPointer<vtkPolyData> tool_poly(const std::vector<tool::Tool>& tools,
                                       const tool::DrawWindow& world) {
  std::vector<Vec3> vertices;
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  std::vector<int> owner;
  for (std::size_t t = 0; t < tools.size(); ++t) {
    const tool::Tool& tool = tools[t];
    const Eigen::Matrix3d r = tool.rotation().toRotationMatrix();
    const tool::DrawWindow local{r.transpose() * (world.centre - tool.position()), world.half_size};
    const tool::Triangulation s = tool.shape().surface(local);
    const auto first = static_cast<vtkIdType>(vertices.size());
    for (const auto& v : s.vertices)
      vertices.push_back(tool.position() + r * v);
    for (const auto& tri : s.triangles) {
      const vtkIdType ids[3] = {first + static_cast<vtkIdType>(tri[0]),
                                first + static_cast<vtkIdType>(tri[1]),
                                first + static_cast<vtkIdType>(tri[2])};
      triangles->InsertNextCell(3, ids);
      owner.push_back(static_cast<int>(t));
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(make_points(vertices));
  poly->SetPolys(triangles);
  add_array<vtkIntArray>(poly->GetCellData(), "tool", owner);
  poly->GetCellData()->SetActiveScalars("tool");
  std::vector<std::string> names;
  names.reserve(tools.size());
  for (const auto& tool : tools)
    names.push_back(tool.name());
  add_names(poly->GetFieldData(), "tool_names", names);
  return poly;
}

}  // namespace

std::vector<std::string> pair_names(const std::vector<std::string>& names) {
  std::vector<std::string> pairs;
  for (std::size_t a = 0; a < names.size(); ++a)
    for (std::size_t b = a; b < names.size(); ++b)
      pairs.push_back(a == b ? names[a] : names[a] + "+" + names[b]);
  return pairs;
}

int pair_index(int a, int b, int n) {
  if (a > b) std::swap(a, b);
  return a * n - a * (a - 1) / 2 + (b - a);
}

FrameSeries::FrameSeries(std::filesystem::path folder, NameTables names, const sim::Simulation& sim,
                         int max_frames)
    : folder_(std::move(folder)),
      names_(std::move(names)),
      reference_(sim.particles().position),
      max_frames_(max_frames) {
  if (max_frames < 0 || max_frames > kMaxFrames)
    throw std::invalid_argument(
        fmt::format("frames: max_frames must lie in [0, {}] (5-digit frame numbers), got {}",
                    kMaxFrames, max_frames));
  std::filesystem::create_directories(folder_ / "frames");
}

bool FrameSeries::write(const sim::Simulation& sim, double displacement, std::string_view reason) {
  if (capped()) return false;
  const auto& ps = sim.particles();
  const auto& mo = sim.motion();
  const auto& bs = sim.bonds();
  const auto& state = sim.bond_state();
  if (ps.size() != reference_.size())
    throw std::invalid_argument(
        fmt::format("frames: the simulation has {} particles, the series began with {}", ps.size(),
                    reference_.size()));
  const int frame = frames_written();
  const double time = sim.time();
  const auto points = make_points(ps.position);

  const auto particles = particle_poly(ps, points);
  auto* pd = particles->GetPointData();
  add_vectors(pd, "velocity", mo.velocity);
  add_vectors(pd, "displacement", ps.size(),
              [&](std::size_t k) { return Vec3(ps.position[k] - reference_[k]); });
  add_vectors(pd, "angular_velocity", mo.angular_velocity);
  add_vectors(pd, "force", mo.force);

  const auto bonds = bond_poly(bs, points);
  auto* cd = bonds->GetCellData();
  add_array<vtkDoubleArray>(cd, "normal_force", state.normal_force);
  add_computed<vtkDoubleArray>(cd, "shear_force", bs.size(),
                               [&](std::size_t k) { return state.shear_force[k].norm(); });
  add_array<vtkDoubleArray>(cd, "tensile_index", state.tensile_index);
  add_array<vtkDoubleArray>(cd, "shear_index", state.shear_index);
  add_array<vtkDoubleArray>(cd, "break_time", state.break_time);
  add_array<vtkIntArray>(cd, "break_mode", state.break_mode);
  cd->SetActiveScalars("status");

  const auto tools = tool_poly(sim.tools(), world_window(ps));

  vtkPolyData* polys[] = {particles, bonds, tools};
  for (int k = 0; k < 3; ++k) {
    add_name_tables(polys[k], names_);
    add_frame_fields(polys[k], frame, time, displacement, reason);
    write_poly(polys[k], folder_ / frame_file(kKinds[k], frame));
  }
  times_.push_back(time);
  write_collections();
  return true;
}

void FrameSeries::write_collections() const {
  for (const char* kind : kKinds) {
    std::vector<PvdEntry> entries;
    entries.reserve(times_.size());
    for (int f = 0; f < frames_written(); ++f)
      entries.push_back({times_[static_cast<std::size_t>(f)], 0, frame_file(kind, f), kind});
    write_atomic(folder_ / (std::string(kind) + ".pvd"), pvd_text(entries));
  }
}

void FrameSeries::write_breaks(const sim::Simulation& sim) const {
  const auto& ps = sim.particles();
  const auto& bs = sim.bonds();
  const auto& breaks = sim.breaks();
  const std::size_t n = breaks.size();
  std::vector<Vec3> midpoints;
  midpoints.reserve(n);
  for (const auto& b : breaks)
    midpoints.push_back(0.5 * (ps.position[bs.i[b.bond]] + ps.position[bs.j[b.bond]]));

  vtkNew<vtkPolyData> poly;
  poly->SetPoints(make_points(midpoints));
  poly->SetVerts(vertex_cells(n));
  auto* pd = poly->GetPointData();
  const auto of_pair = [&](const auto& column, int n_names) {
    return [&column, &bs, &breaks, n_names](std::size_t k) {
      const std::uint32_t b = breaks[k].bond;
      return pair_index(static_cast<int>(column[bs.i[b]]), static_cast<int>(column[bs.j[b]]),
                        n_names);
    };
  };
  add_computed<vtkDoubleArray>(pd, "time", n, [&](std::size_t k) { return breaks[k].time; });
  add_computed<vtkIntArray>(pd, "mode", n, [&](std::size_t k) { return breaks[k].mode; });
  add_computed<vtkIntArray>(pd, "family", n,
                            [&](std::size_t k) { return bs.family[breaks[k].bond]; });
  add_computed<vtkIntArray>(pd, "bond", n, [&](std::size_t k) { return breaks[k].bond; });
  const int n_layers = static_cast<int>(names_.layers.size());
  const int n_sections = static_cast<int>(names_.sections.size());
  add_computed<vtkIntArray>(pd, "layer", n, of_pair(ps.layer, n_layers));
  add_computed<vtkIntArray>(pd, "section", n, of_pair(ps.section, n_sections));
  pd->SetActiveScalars("mode");
  add_name_tables(poly, names_);
  add_names(poly->GetFieldData(), "layer_pair_names", pair_names(names_.layers));
  add_names(poly->GetFieldData(), "section_pair_names", pair_names(names_.sections));
  write_poly(poly, folder_ / "breaks.vtp");
}

}  // namespace stalk::io
