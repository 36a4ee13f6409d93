// VTK XML frames of a running simulation, for ParaView (DESIGN §9). In the output folder:
//   frames/particles_NNNNN.vtp  the particles at frame NNNNN (zero-padded to 5 digits)
//   frames/bonds_NNNNN.vtp      the bonds at that frame, between the same points
//   frames/tools_NNNNN.vtp      the tools' surfaces as triangles, in world coordinates
//   particles.pvd, bonds.pvd, tools.pvd
//                               collections of the frames so far, timestep = simulation time;
//                               rewritten with every frame, so they always name complete files
//   breaks.vtp                  every broken bond so far (write_breaks)
// Units SI: m, s, m/s, rad/s, N.
//
// particles (points at the centres, one vertex cell each), point arrays:
//   id int, radius double m, material int, layer int, section int (0 internode, 1 node),
//   velocity 3×double m/s, displacement 3×double m (centre now − centre when the series began),
//   angular_velocity 3×double rad/s, force 3×double N (total of the last step).
// bonds (the particles' points, one line cell per bond of the BondStore, in bond-id order;
// broken bonds stay, with status 2, so the cells with status 2 are the broken bonds), cell
// arrays:
//   family int, status int (store::BondStatus: 0 none, 1 intact, 2 broken),
//   normal_force double N (fn, tension positive), shear_force double N (|Fs|),
//   tensile_index double (σ/σc), shear_index double (τ/τc) of the last update,
//   break_time double s (NaN while intact: ParaView draws it in the NaN colour and a threshold
//   on break_time leaves intact bonds out), break_mode int (bond::FailureMode: 0 none,
//   1 tensile, 2 shear).
// tools (one set of triangles per tool, counter-clockwise seen from outside; tool::Shape::
// surface), cell array tool int (index into tool_names). A plane is drawn as a square of side
// 1.5 × the diagonal of the spheres' bounding box, centred at the projection of the particles'
// centroid onto it.
// Field data of every frame file: the name tables (material_names, layer_names, section_names,
// family_names; the tools file also tool_names), TimeValue (s, read by ParaView as the time),
// tool_displacement (m, as the caller reports it), frame (the frame number) and frame_reason
// (a string: why the frame was written, e.g. "interval" or "break").
// breaks.vtp (one point with a vertex cell per broken bond, at the midpoint of its two centres
// at the time of writing, in the order the bonds broke), point arrays:
//   time double s, mode int (bond::FailureMode), family int, bond int (bond id),
//   layer int (index into layer_pair_names: "bast" for a bond within one layer, "bast+core"
//   across two, lower layer index first, as the specimen summary names them; the index of
//   layers a ≤ b of n is a·n − a(a − 1)/2 + (b − a)), section int (index into
//   section_pair_names, built the same way: internode, internode+node, node),
//   and the name tables plus layer_pair_names and section_pair_names as field data.
// Every file is written atomically (temporary file, then rename): a killed run leaves the
// files of the last complete frame.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "base/vec3.h"
#include "io/name_tables.h"
#include "sim/simulation.h"

namespace stalk::io {

/// Frame numbers are written with 5 digits, so a series holds at most this many frames.
inline constexpr int kMaxFrames = 100000;

/// The names of the pairs a ≤ b of `names`, "a" when a = b and "a+b" otherwise, in the order of
/// pair_index.
std::vector<std::string> pair_names(const std::vector<std::string>& names);
/// Index of the pair (a, b), taken in either order, among the pairs of n names.
int pair_index(int a, int b, int n);

class FrameSeries {
 public:
  /// Output into `folder` (frames/ is created in it, and the folder if missing). The reference of
  /// the displacement arrays is the particles' positions in `sim` now. At most `max_frames` frames
  /// are written (0 ≤ max_frames ≤ kMaxFrames, std::invalid_argument otherwise), so that a run
  /// cannot fill the disk.
  FrameSeries(std::filesystem::path folder, NameTables names, const sim::Simulation& sim,
              int max_frames);

  /// Writes the next frame (particles, bonds, tools) and rewrites the three .pvd files.
  /// `displacement` (m) and `reason` are stored as field data. Returns false, writing nothing,
  /// once max_frames frames have been written. A simulation with another particle count than
  /// at construction is std::invalid_argument.
  bool write(const sim::Simulation& sim, double displacement, std::string_view reason);
  /// Writes breaks.vtp: every bond broken so far (sim.breaks()).
  void write_breaks(const sim::Simulation& sim) const;

  int frames_written() const { return static_cast<int>(times_.size()); }
  int max_frames() const { return max_frames_; }
  bool capped() const { return frames_written() >= max_frames_; }

 private:
  void write_collections() const;

  std::filesystem::path folder_;
  NameTables names_;
  std::vector<base::Vec3> reference_;
  int max_frames_;
  std::vector<double> times_;  ///< of the frames written
};

}  // namespace stalk::io
