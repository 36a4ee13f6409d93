// One explicit DEM simulation: the stores, the tools and grips, the settings, and the step loop
// (DESIGN §5–8). No globals: two simulations can live in one process.
//
// Step (velocity Verlet, translation and rotation; spheres I = 2/5 m r²):
//   1. v ← v + ½Δt F/m, ω ← ω + ½Δt T/I              (half kick, with the forces of the last step)
//   2. x ← x + Δt v; tools and grips move by Δt of their motion
//   3. neighbour list rebuilt if any particle moved ≥ s/2 since the last build, or a particle
//      and a tool together moved ≥ s
//   4. forces: bonds, then contacts (particle pairs, particle–tool), each writing its own row;
//      then every particle sums its rows in a fixed order (bond id, contact id): the result does
//      not depend on the number of threads, bit for bit, and no double is added atomically;
//      last, each particle's rolling friction is resolved against the sum (hertz_mindlin.h)
//   5. v ← v + ½Δt F/m, ω ← ω + ½Δt T/I
// The bond and tangential-spring increments use the half-step velocities of 1, the ones that
// moved the centres in 2, so each increment equals the displacement of the step.
// Local damping (Cundall): each component of F is reduced by α|F_c| sign(v_c) in the kicks.
// Divergence: a non-finite centre or a particle moving more than half its radius in one step
// stops the run with a NumericalError naming the step, the time and the particle.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "bond/parallel_bond_lanes.h"
#include "contact/hertz_mindlin_lanes.h"
#include "neighbor/verlet_list.h"
#include "sim/blocks.h"
#include "sim/energy.h"
#include "sim/material_table.h"
#include "sim/settings.h"
#include "sim/stability.h"
#include "sim/time_step.h"
#include "store/bond_state_store.h"
#include "store/bond_store.h"
#include "store/contact_store.h"
#include "store/motion_store.h"
#include "store/particle_store.h"
#include "tool/tool.h"

namespace stalk::sim {

using base::Vec3;

/// Particles of an end zone moved together at a prescribed velocity. Each gripped particle
/// turns at the grip's angular velocity about its own centre (a clamp: zero), or, with
/// holds_spin false, turns freely under its torque (a pin).
struct Grip {
  std::string name;
  std::vector<std::uint32_t> particles;  ///< sorted
  Vec3 velocity = Vec3::Zero();          ///< m/s
  Vec3 angular_velocity = Vec3::Zero();  ///< rad/s, of each particle about its centre
  bool holds_spin = true;
  Vec3 reaction = Vec3::Zero();  ///< N, force the rest exerts on the grip's particles
  double work = 0.0;             ///< J, done by the grip's drive
};

struct BreakEvent {
  std::uint32_t bond = 0;
  double time = 0.0;
  std::uint8_t mode = 0;  ///< bond::FailureMode
};

/// What the stability checks of a run found (Settings::stability_interval).
struct StabilityRecord {
  StabilityBound last;                ///< the last check
  StabilityBound lowest;              ///< the smallest bound seen
  double lowest_time = 0.0;           ///< s, when
  double max_ratio = 0.0;             ///< largest Δt / bound
  double first_exceeded_time = -1.0;  ///< s, first check with Δt above the bound; < 0 never
  StabilityBound first_exceeded;      ///< the bound then
  double smallest_step = 0.0, largest_step = 0.0;  ///< s, of the steps taken
  std::int64_t n_checks = 0, n_step_changes = 0;
};

class Simulation {
 public:
  /// The specimen's particles and bonds, the material table (particle material indices refer
  /// to it) and the settings. Bonds must be sorted by (i, j) with i < j. An explicit time step
  /// above the bond stability limit is std::invalid_argument.
  Simulation(store::ParticleStore particles, store::BondStore bonds, MaterialTable materials,
             Settings settings);

  /// Adds a tool (its material indexes the table); returns its index.
  int add_tool(tool::Tool tool);
  /// Makes the listed particles a grip; returns its index. A particle in two grips is
  /// std::invalid_argument.
  int add_grip(std::string name, std::vector<std::uint32_t> particles, const Vec3& velocity,
               bool holds_spin = true);

  void step();
  void run(std::int64_t n_steps);
  /// OpenMP threads of the next steps (≥ 1). The results do not depend on it, so a run may
  /// change it between steps (bench/bench_engine.cpp alternates 1 and 2 in one run).
  void set_threads(int n_threads);

  // State.
  const store::ParticleStore& particles() const { return particles_; }
  store::ParticleStore& particles() { return particles_; }
  const store::MotionStore& motion() const { return motion_; }
  store::MotionStore& motion() { return motion_; }
  const store::BondStore& bonds() const { return bonds_; }
  const store::BondStateStore& bond_state() const { return bond_state_; }
  const store::ContactStore& contacts() const { return contacts_; }
  const store::ToolContactStore& tool_contacts() const { return tool_contacts_; }
  std::vector<tool::Tool>& tools() { return tools_; }
  const std::vector<tool::Tool>& tools() const { return tools_; }
  std::vector<Grip>& grips() { return grips_; }
  const std::vector<Grip>& grips() const { return grips_; }
  const MaterialTable& materials() const { return materials_; }
  const Settings& settings() const { return settings_; }

  double time() const { return time_; }
  std::int64_t step_count() const { return step_; }
  double time_step() const { return dt_; }
  const TimeStepLimits& limits() const { return limits_; }
  /// The stability bound of the present state (sim/stability.h): bonds with their loads,
  /// touching contacts, dashpots. Allocation-free once the stores are built.
  StabilityBound state_stability();
  const StabilityRecord& stability() const { return stability_; }
  /// Stored energies now, plus the work and dissipation accumulated so far.
  Energy energy() const;
  std::size_t n_broken_bonds() const { return breaks_.size(); }
  /// Bonds broken so far, in the order they broke (within a step, by bond id).
  const std::vector<BreakEvent>& breaks() const { return breaks_; }
  std::size_t n_rebuilds() const { return verlet_.n_builds(); }
  /// Number of particle pairs and particle–tool pairs whose physical spheres overlap.
  std::size_t n_touching() const;

  /// Forces from the current state without moving anything (called by the constructor and by
  /// add_tool / add_grip; call after editing positions or velocities between steps).
  void refresh();

 private:
  // Per-block work of the step; each returns or writes only its block's partial results.
  double kick_block(std::size_t begin, std::size_t end);
  void drift_block(std::size_t block, std::size_t begin, std::size_t end);
  void bond_block(std::size_t block, std::size_t begin, std::size_t end);
  void damped_bond_block(std::size_t block, std::size_t begin, std::size_t end);
  /// Bond k fails in the state its columns now hold: its loads are dropped and broke_[k] set
  /// (finish_interactions marks it broken); returns the energy its springs held, J.
  double break_bond(std::size_t k, bond::FailureMode mode);
  /// The mass and moment of inertia a dashpot (contact or bond damping) sees: the particle's,
  /// infinite while a grip drives it.
  double dashpot_mass(std::uint32_t p) const {
    return motion_.driver[p] >= 0 ? std::numeric_limits<double>::infinity()
                                  : 1.0 / motion_.inverse_mass[p];
  }
  double dashpot_inertia(std::uint32_t p) const {
    return motion_.driver[p] >= 0 ? std::numeric_limits<double>::infinity()
                                  : 1.0 / motion_.inverse_inertia[p];
  }
  void contact_block(std::size_t block, std::size_t begin, std::size_t end);
  /// The lanes' gathers of the touching rows row[0..n) (their d and radii already loaded), and
  /// the write-back of their outputs.
  void load_contact_lanes(contact::ContactLanes& lanes, int n, const std::uint32_t* row) const;
  void store_contact_lanes(const contact::ContactLanes& lanes, int n, const std::uint32_t* row);
  void tool_contact_block(std::size_t block, std::size_t begin, std::size_t end);
  double gather_block(std::size_t begin, std::size_t end);  ///< returns the rolling dissipation
  void size_partials();
  void finish_drift();
  void finish_interactions();
  bool needs_rebuild() const;
  void rebuild();
  void build_bond_adjacency();
  void interaction_blocks();  ///< inside a parallel region; no barrier at the end
  void compute_forces();
  void sensor_pass(bool accumulate_work);
  void check_stability();

  store::ParticleStore particles_;
  store::BondStore bonds_;
  bond::BondConstants bond_constants_;  ///< the lanes' per-bond constants (bonds_ is fixed)
  MaterialTable materials_;
  Settings settings_;
  store::MotionStore motion_;
  store::BondStateStore bond_state_;
  store::ContactStore contacts_;
  store::ToolContactStore tool_contacts_;
  std::vector<tool::Tool> tools_;
  std::vector<Grip> grips_;
  std::vector<BreakEvent> breaks_;
  std::vector<int> used_materials_;  ///< materials of the particles

  TimeStepLimits limits_;
  StabilityRows stability_rows_;
  StabilityRecord stability_;
  double dt_ = 0.0;
  double increment_dt_ = 0.0;  ///< Δt of the history increments; 0 while refreshing
  double time_ = 0.0;
  std::int64_t step_ = 0;
  double skin_ = 0.0;

  // Neighbour list and adjacency (CSR: per particle, rows of bonds / contacts / tool contacts
  // that act on it, ascending; entry = row << 1 | side, side 1 when the particle is j).
  neighbor::VerletList verlet_;
  std::vector<double> reach_;
  std::vector<std::uint32_t> new_i_, new_j_;
  store::ContactStore spare_contacts_;
  store::ToolContactStore spare_tool_contacts_;
  std::vector<std::uint32_t> bond_offset_, bond_entry_;
  std::vector<std::uint32_t> contact_offset_, contact_entry_;
  std::vector<std::uint32_t> tool_offset_, tool_entry_;
  std::vector<std::uint32_t> bond_first_;  ///< per particle, first bond with i = particle
  std::vector<Vec3> tool_position_at_build_;
  std::vector<double> tool_angle_since_build_;
  std::vector<double> tool_extent_;
  std::vector<Vec3> tool_old_force_, tool_old_torque_;

  // Per-block partial results (fixed blocks, so reductions do not depend on the thread count).
  struct Partials {
    std::vector<double> kick, drift_max, bond_released, bond_damped, contact, tool, rolling;
    std::vector<std::int64_t> first_bad, n_broken;
  } part_;
  std::vector<std::uint8_t> broke_;
  double max_drift_sq_ = 0.0;

  // Each parallel pass's blocks, shared out as they are done (blocks.h), and the number of the
  // present passes, counted up once per step and once per compute_forces (whose two regions
  // use different claims).
  BlockClaims drift_claims_, bond_claims_, contact_claims_, tool_claims_, gather_claims_;
  std::uint64_t pass_ = 0;

  // Accumulated work and dissipation.
  Energy accumulated_;
};

}  // namespace stalk::sim
