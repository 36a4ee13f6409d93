#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "base/error.h"
#include "bond/parallel_bond.h"
#include "sim/blocks.h"

namespace stalk::sim {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

Simulation::Simulation(store::ParticleStore particles, store::BondStore bonds,
                       MaterialTable materials, Settings settings)
    : particles_(std::move(particles)),
      bonds_(std::move(bonds)),
      bond_constants_(bonds_),
      materials_(std::move(materials)),
      settings_(std::move(settings)) {
  const std::size_t n = particles_.size();
  if (n > std::numeric_limits<std::uint32_t>::max() / 2)
    throw std::invalid_argument("too many particles for 32-bit ids");
  for (std::size_t k = 0; k < bonds_.size(); ++k) {
    if (bonds_.i[k] >= bonds_.j[k] || bonds_.j[k] >= n)
      throw std::invalid_argument(
          fmt::format("bond {} joins {} and {}: need i < j < {}", k, bonds_.i[k], bonds_.j[k], n));
    if (k > 0 && std::pair(bonds_.i[k - 1], bonds_.j[k - 1]) >= std::pair(bonds_.i[k], bonds_.j[k]))
      throw std::invalid_argument(fmt::format("bonds are not sorted by (i, j) at bond {}", k));
  }
  for (std::size_t p = 0; p < n; ++p)
    if (particles_.material[p] >= materials_.size())
      throw std::invalid_argument(fmt::format("particle {} has material {} of {}", p,
                                              particles_.material[p], materials_.size()));
  used_materials_ = used_materials(particles_.material);
  if (const auto m = materials_.missing_pair(used_materials_, used_materials_))
    materials_.require_pair(m->first, m->second);
  if (!(settings_.density_scaling >= 1.0))
    throw std::invalid_argument("density scaling must be ≥ 1");
  if (!(settings_.local_damping >= 0.0 && settings_.local_damping < 1.0))
    throw std::invalid_argument("local damping must be in [0, 1)");

  motion_.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const double m = particles_.mass[p] * settings_.density_scaling;
    motion_.inverse_mass[p] = 1.0 / m;
    motion_.inverse_inertia[p] = 1.0 / (0.4 * m * particles_.radius[p] * particles_.radius[p]);
  }
  bond_state_.resize(bonds_.size());
  bond_first_.assign(n + 1, 0);
  for (std::size_t k = 0; k < bonds_.size(); ++k)
    ++bond_first_[bonds_.i[k] + 1];
  for (std::size_t p = 0; p < n; ++p)
    bond_first_[p + 1] += bond_first_[p];
  build_bond_adjacency();
  broke_.assign(bonds_.size(), 0);
  breaks_.reserve(bonds_.size());

  limits_ = time_step_limits(particles_, bonds_, materials_, settings_.density_scaling,
                             settings_.rayleigh_fraction, settings_.bond_fraction);
  dt_ = settings_.time_step > 0 ? settings_.time_step : limits_.automatic;
  increment_dt_ = dt_;
  if (settings_.time_step > limits_.bond_stable)
    throw std::invalid_argument(fmt::format(
        "time step {:.4g} s is above the stability limit {:.4g} s of the bonds (particle {}); "
        "use at most {:.4g} s or leave it automatic",
        settings_.time_step, limits_.bond_stable, limits_.bond_critical, limits_.bond_stable));
  if (!(dt_ > 0) || !std::isfinite(dt_))
    throw std::invalid_argument("no time step: give one, or particles with a finite one");

  double r_min = kInfinity;
  for (std::size_t p = 0; p < n; ++p)
    r_min = std::min(r_min, particles_.radius[p]);
  skin_ = settings_.skin > 0 ? settings_.skin : (n > 0 ? 0.25 * r_min : 1e-3);
  reach_.resize(n);
  for (std::size_t p = 0; p < n; ++p)
    reach_[p] = particles_.contact_radius[p] + 0.5 * skin_;
  refresh();
}

int Simulation::add_tool(tool::Tool tool) {
  if (tool.material() < 0 || static_cast<std::size_t>(tool.material()) >= materials_.size())
    throw std::invalid_argument("tool " + tool.name() + " has no material of the table");
  if (const auto m = materials_.missing_pair(used_materials_, {tool.material()}))
    materials_.require_pair(m->first, m->second);
  if (tools_.size() >= std::numeric_limits<std::uint16_t>::max())
    throw std::invalid_argument("too many tools");
  tools_.push_back(std::move(tool));
  refresh();
  return static_cast<int>(tools_.size()) - 1;
}

int Simulation::add_grip(std::string name, std::vector<std::uint32_t> particles,
                         const Vec3& velocity, bool holds_spin) {
  std::sort(particles.begin(), particles.end());
  particles.erase(std::unique(particles.begin(), particles.end()), particles.end());
  const auto g = static_cast<std::int16_t>(grips_.size());
  for (const std::uint32_t p : particles) {
    if (p >= particles_.size())
      throw std::invalid_argument(fmt::format("grip {}: no particle {}", name, p));
    if (motion_.driver[p] >= 0)
      throw std::invalid_argument(fmt::format("grip {}: particle {} already belongs to grip {}",
                                              name, p, grips_[motion_.driver[p]].name));
    motion_.driver[p] = g;
    motion_.velocity[p] = velocity;
    if (holds_spin) motion_.angular_velocity[p].setZero();
  }
  grips_.push_back({std::move(name), std::move(particles), velocity, Vec3::Zero(), holds_spin,
                    Vec3::Zero(), 0.0});
  refresh();
  return g;
}

void Simulation::refresh() {
  // Loads of the present state: no increment of any history, nothing accumulated.
  const Energy kept = accumulated_;
  const std::size_t n_breaks = breaks_.size();
  increment_dt_ = 0.0;
  rebuild();
  compute_forces();
  sensor_pass(false);
  increment_dt_ = dt_;
  accumulated_ = kept;
  check_stability();
  if (breaks_.size() != n_breaks)
    throw std::invalid_argument(
        "bonds break in the initial state: the loads exceed their strength");
}

void Simulation::step() {
  // One team for the whole step: the serial parts run on one thread between barriers, and an
  // error there (a diverging run) is carried out of the region and rethrown.
  std::exception_ptr failure;
  ++pass_;
  parallel_region(settings_.n_threads, [&] {
    // 1–2: half kick and drift, fused per particle.
    for_blocks_shared(particles_.size(), drift_claims_.data(), pass_,
                      [&](std::size_t blk, std::size_t begin, std::size_t end) {
                        part_.kick[blk] = kick_block(begin, end);
                        drift_block(blk, begin, end);
                      });
#pragma omp barrier
#pragma omp single
    {
      try {
        finish_drift();
        for (std::size_t t = 0; t < tools_.size(); ++t) {
          tools_[t].advance(dt_);
          tool_angle_since_build_[t] += tools_[t].motion().angular_velocity.norm() * dt_;
        }
        // 3: neighbours.
        if (needs_rebuild()) rebuild();
      } catch (...) {
        failure = std::current_exception();
      }
    }  // the implicit barrier of single publishes `failure`, and any claims it re-created
    if (failure) return;
    // 4: interactions, ...
    interaction_blocks();
#pragma omp barrier
    // ... then the sum on each particle fused with the second half kick (5); the interactions'
    // partial sums and break events are collected after the region (nothing here reads them).
    for_blocks_shared(particles_.size(), gather_claims_.data(), pass_,
                      [&](std::size_t blk, std::size_t begin, std::size_t end) {
                        part_.rolling[blk] = gather_block(begin, end);
                        part_.kick[blk] = kick_block(begin, end);
                      });
  });
  if (failure) std::rethrow_exception(failure);
  finish_interactions();
  for (std::size_t b = 0; b < n_blocks(particles_.size()); ++b) {
    accumulated_.dissipated_contact += part_.rolling[b];
    if (settings_.local_damping > 0) accumulated_.dissipated_damping += part_.kick[b];
  }
  sensor_pass(true);
  time_ += dt_;
  ++step_;
  if (settings_.stability_interval > 0 && step_ % settings_.stability_interval == 0)
    check_stability();
}

void Simulation::set_threads(int n_threads) {
  if (n_threads < 1) throw std::invalid_argument("threads must be at least 1");
  settings_.n_threads = n_threads;
}

void Simulation::check_stability() {
  const StabilityBound b = state_stability();
  StabilityRecord& r = stability_;
  // The step changes only here, so the range of the steps taken is kept here too.
  if (r.n_checks == 0) r.smallest_step = r.largest_step = dt_;
  ++r.n_checks;
  r.last = b;
  if (b.bound < r.lowest.bound) r.lowest = b, r.lowest_time = time_;
  if (settings_.adaptive_time_step && settings_.time_step <= 0) {
    const double target = std::min(settings_.rayleigh_fraction * limits_.rayleigh,
                                   settings_.stability_fraction * b.bound);
    if (target < dt_ || target > 1.25 * dt_) {
      dt_ = target, ++r.n_step_changes;
      if (increment_dt_ > 0) increment_dt_ = dt_;  // not while refreshing
      r.smallest_step = std::min(r.smallest_step, dt_);
      r.largest_step = std::max(r.largest_step, dt_);
    }
  }
  const double ratio = dt_ / b.bound;
  r.max_ratio = std::max(r.max_ratio, ratio);
  if (ratio > 1.0 && r.first_exceeded_time < 0) r.first_exceeded_time = time_, r.first_exceeded = b;
}

void Simulation::run(std::int64_t n_steps) {
  for (std::int64_t s = 0; s < n_steps; ++s)
    step();
}

void Simulation::size_partials() {
  // Called at the end of every rebuild, the one place the stores grow, so the step loop does
  // not allocate.
  const auto grow = [](auto& v, std::size_t n) {
    if (v.size() < n) v.resize(n);
  };
  const std::size_t np = n_blocks(particles_.size()), nb = n_blocks(bonds_.size());
  grow(part_.kick, np), grow(part_.drift_max, np), grow(part_.first_bad, np);
  grow(part_.rolling, np);
  grow(part_.bond_released, nb), grow(part_.bond_damped, nb), grow(part_.n_broken, nb);
  grow(part_.contact, n_blocks(contacts_.i.capacity()));
  grow(part_.tool, n_blocks(tool_contacts_.particle.capacity()));
  drift_claims_.grow_to(np), gather_claims_.grow_to(np), bond_claims_.grow_to(nb);
  contact_claims_.grow_to(n_blocks(contacts_.i.capacity()));
  tool_claims_.grow_to(n_blocks(tool_contacts_.particle.capacity()));
  if (stability_rows_.stiffness_t.size() != particles_.size())
    stability_rows_.reset(particles_.size());
}

double Simulation::kick_block(std::size_t begin, std::size_t end) {
  const double h = 0.5 * dt_;
  const double alpha = settings_.local_damping;
  double dissipated = 0.0;
  for (std::size_t p = begin; p < end; ++p) {
    const Grip* grip =
        motion_.driver[p] >= 0 ? &grips_[static_cast<std::size_t>(motion_.driver[p])] : nullptr;
    if (grip) {
      motion_.velocity[p] = grip->velocity;
      if (grip->holds_spin) {
        motion_.angular_velocity[p] = grip->angular_velocity;
        continue;
      }
    }
    Vec3 f = grip ? Vec3(Vec3::Zero()) : Vec3(motion_.force[p]);
    Vec3 t = motion_.torque[p];
    Vec3& v = motion_.velocity[p];
    Vec3& w = motion_.angular_velocity[p];
    if (alpha > 0) {
      for (int c = 0; c < 3; ++c) {
        const double df = alpha * std::abs(f[c]), dt = alpha * std::abs(t[c]);
        dissipated += (df * std::abs(v[c]) + dt * std::abs(w[c])) * h;
        f[c] -= v[c] > 0 ? df : (v[c] < 0 ? -df : 0.0);
        t[c] -= w[c] > 0 ? dt : (w[c] < 0 ? -dt : 0.0);
      }
    }
    if (!grip) v += (h * motion_.inverse_mass[p]) * f;
    w += (h * motion_.inverse_inertia[p]) * t;
  }
  return dissipated;
}

void Simulation::drift_block(std::size_t blk, std::size_t begin, std::size_t end) {
  double max_sq = 0.0;
  std::int64_t bad = -1;
  for (std::size_t p = begin; p < end; ++p) {
    const Vec3 step = dt_ * motion_.velocity[p];
    Vec3& x = particles_.position[p];
    x += step;
    const double limit = 0.5 * particles_.radius[p];
    if (bad < 0 && !(x.allFinite() && step.squaredNorm() <= limit * limit))
      bad = static_cast<std::int64_t>(p);
    max_sq = std::max(max_sq, (x - motion_.position_at_build[p]).squaredNorm());
  }
  part_.drift_max[blk] = max_sq;
  part_.first_bad[blk] = bad;
}

void Simulation::finish_drift() {
  const std::size_t nb = n_blocks(particles_.size());
  max_drift_sq_ = 0.0;
  for (std::size_t b = 0; b < nb; ++b) {
    if (settings_.local_damping > 0) accumulated_.dissipated_damping += part_.kick[b];
    if (part_.first_bad[b] >= 0) {
      const auto p = static_cast<std::size_t>(part_.first_bad[b]);
      const Vec3& x = particles_.position[p];
      const Vec3& v = motion_.velocity[p];
      throw base::NumericalError(fmt::format(
          "the run diverged at step {} (t = {:.6g} s): particle {} at ({:.4g}, {:.4g}, {:.4g}) m "
          "moves at {:.4g} m/s, {:.3g} of its radius per step (limit 0.5); reduce the time step "
          "(now {:.4g} s, bond limit {:.4g} s, Rayleigh step {:.4g} s) or check the stiffness",
          step_ + 1, time_ + dt_, p, x[0], x[1], x[2], v.norm(),
          v.norm() * dt_ / particles_.radius[p], dt_, limits_.bond_stable, limits_.rayleigh));
    }
    max_drift_sq_ = std::max(max_drift_sq_, part_.drift_max[b]);
  }
}

bool Simulation::needs_rebuild() const {
  const double moved = std::sqrt(max_drift_sq_);
  if (2.0 * moved >= skin_) return true;
  for (std::size_t t = 0; t < tools_.size(); ++t) {
    const double tool_moved = (tools_[t].position() - tool_position_at_build_[t]).norm() +
                              tool_angle_since_build_[t] * tool_extent_[t];
    if (moved + tool_moved >= skin_) return true;
  }
  return false;
}

Energy Simulation::energy() const {
  Energy e = accumulated_;
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    if (const int g = motion_.driver[p]; g >= 0) {
      if (!grips_[static_cast<std::size_t>(g)].holds_spin)
        e.kinetic += 0.5 * motion_.angular_velocity[p].squaredNorm() / motion_.inverse_inertia[p];
      continue;
    }
    e.potential -= motion_.external_force[p].dot(particles_.position[p]);
    e.kinetic += 0.5 * motion_.velocity[p].squaredNorm() / motion_.inverse_mass[p] +
                 0.5 * motion_.angular_velocity[p].squaredNorm() / motion_.inverse_inertia[p];
    e.potential -= particles_.mass[p] * settings_.gravity.dot(particles_.position[p]);
  }
  for (std::size_t k = 0; k < bonds_.size(); ++k) {
    if (bonds_.status[k] != store::BondStatus::intact) continue;
    e.bond_strain += bond_constants_.strain_energy(
        k, {bond_state_.normal_force[k], bond_state_.shear_force[k], bond_state_.twisting_moment[k],
            bond_state_.bending_moment[k]});
  }
  for (std::size_t k = 0; k < contacts_.size(); ++k)
    e.contact_strain += contacts_.energy[k];
  for (std::size_t k = 0; k < tool_contacts_.size(); ++k)
    e.contact_strain += tool_contacts_.energy[k];
  return e;
}

std::size_t Simulation::n_touching() const {
  std::size_t count = 0;
  for (const double d : contacts_.overlap)
    count += d > 0;
  for (const double d : tool_contacts_.overlap)
    count += d > 0;
  return count;
}

}  // namespace stalk::sim
