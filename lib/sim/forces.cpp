// Force evaluation of the step loop: every pass writes only its own rows (bonds, contacts,
// tool contacts) and per-block partial sums; the gather pass then adds each particle's rows in
// ascending order. See simulation.h.
#include <algorithm>
#include <cmath>

#include "bond/parallel_bond.h"
#include "contact/hertz_mindlin.h"
#include "contact/hertz_mindlin_lanes.h"
#include "sim/blocks.h"
#include "sim/simulation.h"

namespace stalk::sim {

namespace {

constexpr double kSideSign[2] = {1.0, -1.0};  // a pair's force on i, on j

/// 8/15 E* √R* δ^(5/2) + ½ St |δt|² = 2/5 Fn,elastic δ + ½ St |δt|²: the energy a
/// Hertz–Mindlin contact holds, from the stiffness the kernel used this step.
double contact_energy(const contact::ContactForces& f, double overlap, const Vec3& spring) {
  return 0.4 * f.elastic_normal_force * overlap +
         0.5 * f.tangential_stiffness * spring.squaredNorm();
}

}  // namespace

void Simulation::interaction_blocks() {
  // The blocks of each pass shared out as they are done (blocks.h): the thread its host runs
  // faster, or the one that did not run the serial part before, takes more of the bond blocks,
  // and of the contact blocks after them.
  for_blocks_shared(bonds_.size(), bond_claims_.data(), pass_,
                    [&](std::size_t b, std::size_t i, std::size_t e) { bond_block(b, i, e); });
  for_blocks_shared(contacts_.size(), contact_claims_.data(), pass_,
                    [&](std::size_t b, std::size_t i, std::size_t e) { contact_block(b, i, e); });
  for_blocks_shared(
      tool_contacts_.size(), tool_claims_.data(), pass_,
      [&](std::size_t b, std::size_t i, std::size_t e) { tool_contact_block(b, i, e); });
}

void Simulation::compute_forces() {
  ++pass_;
  parallel_region(settings_.n_threads, [&] { interaction_blocks(); });
  finish_interactions();
  parallel_region(settings_.n_threads, [&] {
    for_blocks_shared(particles_.size(), gather_claims_.data(), pass_,
                      [&](std::size_t blk, std::size_t begin, std::size_t end) {
                        part_.rolling[blk] = gather_block(begin, end);
                      });
  });
}

void Simulation::finish_interactions() {
  const double t_end = time_ + dt_;
  for (std::size_t b = 0; b < n_blocks(bonds_.size()); ++b) {
    accumulated_.broken_bonds += part_.bond_released[b];
    accumulated_.dissipated_bond_damping += part_.bond_damped[b];
    if (part_.n_broken[b] == 0) continue;
    const std::size_t end = std::min(bonds_.size(), (b + 1) * kBlock);
    for (std::size_t k = b * kBlock; k < end; ++k)
      if (broke_[k]) {
        bonds_.status[k] = store::BondStatus::broken;
        breaks_.push_back({static_cast<std::uint32_t>(k), t_end, bond_state_.break_mode[k]});
        broke_[k] = 0;
      }
  }
  for (std::size_t b = 0; b < n_blocks(contacts_.size()); ++b)
    accumulated_.dissipated_contact += part_.contact[b];
  for (std::size_t b = 0; b < n_blocks(tool_contacts_.size()); ++b)
    accumulated_.dissipated_contact += part_.tool[b];
}

void Simulation::bond_block(std::size_t blk, std::size_t begin, std::size_t end) {
  if (settings_.bond_damping > 0) return damped_bond_block(blk, begin, end);
  // The intact bonds of the block, kLanes at a time, through the lanes; rare lanes (a bond's
  // first update, a large spin) take the scalar kernel (parallel_bond_lanes.h). A bond that
  // fails keeps the state it failed in, beside the indices that broke it.
  const bond::BondColumns columns{bonds_.i.data(),
                                  bonds_.j.data(),
                                  particles_.position.data(),
                                  motion_.velocity.data(),
                                  motion_.angular_velocity.data(),
                                  particles_.radius.data(),
                                  &bond_constants_,
                                  bond_state_.normal_force.data(),
                                  bond_state_.shear_force.data(),
                                  bond_state_.twisting_moment.data(),
                                  bond_state_.bending_moment.data(),
                                  bond_state_.previous_normal.data(),
                                  bond_state_.force_i.data(),
                                  bond_state_.torque_i.data(),
                                  bond_state_.torque_j.data(),
                                  bond_state_.tensile_index.data(),
                                  bond_state_.shear_index.data()};
  bond::BondLanes lanes;  // on the stack: the step loop does not allocate
  std::uint32_t row[bond::kLanes];
  double released = 0.0;
  std::int64_t n_broken = 0;
  std::size_t k = begin;
  while (k < end) {
    int n = 0;
    for (; k < end && n < bond::kLanes; ++k)
      if (bonds_.status[k] == store::BondStatus::intact) row[n++] = static_cast<std::uint32_t>(k);
    if (n == 0) break;
    if (row[n - 1] - row[0] == static_cast<std::uint32_t>(n - 1) &&
        !bond::load_bodies_rows(lanes, n, row[0], columns, increment_dt_)) {
      bond::update_rows(lanes, n, row[0], columns, increment_dt_);
    } else {
      bond::load_rows(lanes, n, row, columns);
      bond::update_lanes(lanes, n, increment_dt_);
      for (int l = 0; l < n; ++l)
        if (bond::needs_reference(lanes, l))
          bond::update_lane_reference(lanes, l, bond::parameters_of(bonds_, row[l]), increment_dt_);
      bond::store_rows(lanes, n, row, columns);
    }
    for (int l = 0; l < n; ++l) {
      const bond::FailureMode mode =
          bond::failure_mode(bond_state_.tensile_index[row[l]], bond_state_.shear_index[row[l]]);
      if (mode == bond::FailureMode::none) continue;
      released += break_bond(row[l], mode);
      ++n_broken;
    }
  }
  part_.bond_released[blk] = released;
  part_.bond_damped[blk] = 0.0;
  part_.n_broken[blk] = n_broken;
}

double Simulation::break_bond(std::size_t k, bond::FailureMode mode) {
  // The status changes in finish_interactions, after the pass: the contact pass, running beside
  // this one on other threads, reads the statuses of bonds in every block.
  const bond::BondState s{bond_state_.normal_force[k], bond_state_.shear_force[k],
                          bond_state_.twisting_moment[k], bond_state_.bending_moment[k]};
  bond_state_.break_time[k] = time_ + dt_;
  bond_state_.break_mode[k] = static_cast<std::uint8_t>(mode);
  bond_state_.force_i[k].setZero(), bond_state_.torque_i[k].setZero();
  bond_state_.torque_j[k].setZero();
  broke_[k] = 1;
  return bond_constants_.strain_energy(k, s);
}

void Simulation::damped_bond_block(std::size_t blk, std::size_t begin, std::size_t end) {
  const double zeta = settings_.bond_damping;
  const auto body = [&](std::uint32_t p) {
    return bond::BodyMotion{
        particles_.position[p], motion_.velocity[p], motion_.angular_velocity[p],
        particles_.radius[p],   dashpot_mass(p),     dashpot_inertia(p)};
  };
  double released = 0.0, damped = 0.0;
  std::int64_t n_broken = 0;
  for (std::size_t k = begin; k < end; ++k) {
    if (bonds_.status[k] != store::BondStatus::intact) continue;
    const bond::BodyMotion bi = body(bonds_.i[k]), bj = body(bonds_.j[k]);
    const bond::BondKinematics kin =
        bond::bond_kinematics(bi, bj, bond_state_.previous_normal[k], increment_dt_);
    const bond::BondParameters par = bond::parameters_of(bonds_, k, zeta);
    const bond::BondState old{bond_state_.normal_force[k], bond_state_.shear_force[k],
                              bond_state_.twisting_moment[k], bond_state_.bending_moment[k]};
    const bond::BondUpdate up = bond::update_parallel_bond(par, old, kin);
    bond_state_.tensile_index[k] = up.failure.tensile_index;
    bond_state_.shear_index[k] = up.failure.shear_index;
    bond_state_.normal_force[k] = up.state.normal_force;
    bond_state_.shear_force[k] = up.state.shear_force;
    bond_state_.twisting_moment[k] = up.state.twisting_moment;
    bond_state_.bending_moment[k] = up.state.bending_moment;
    bond_state_.previous_normal[k] = kin.normal;
    if (up.failure.mode != bond::FailureMode::none) {
      released += break_bond(k, up.failure.mode);
      ++n_broken;
      continue;
    }
    bond_state_.force_i[k] = up.loads.force_i;
    bond_state_.torque_i[k] = up.loads.torque_i;
    bond_state_.torque_j[k] = up.loads.torque_j;
    bond::BondParameters elastic = par;
    elastic.damping_ratio = 0.0;
    const bond::BondLoads e = bond::bond_loads(elastic, up.state, kin);
    const double power = (up.loads.force_i - e.force_i).dot(bi.velocity) +
                         (up.loads.torque_i - e.torque_i).dot(bi.angular_velocity) +
                         (up.loads.force_j - e.force_j).dot(bj.velocity) +
                         (up.loads.torque_j - e.torque_j).dot(bj.angular_velocity);
    damped -= power * dt_;
  }
  part_.bond_released[blk] = released;
  part_.bond_damped[blk] = damped;
  part_.n_broken[blk] = n_broken;
}

void Simulation::contact_block(std::size_t blk, std::size_t begin, std::size_t end) {
  // The rows are taken kContactLanes at a time: the touching ones go through the lanes
  // (hertz_mindlin_lanes.h), the rest are cleared, and then each row's share of the dissipation
  // is added in row order, as a row-by-row loop adds it.
  constexpr int kLanes = contact::kContactLanes;
  const bool bonded_contact = settings_.bonded_pairs_contact;
  contact::ContactLanes lanes;  // on the stack: the step loop does not allocate
  std::uint32_t row[kLanes];
  double share[kLanes];
  double dissipated = 0.0;
  for (std::size_t first = begin; first < end; first += kLanes) {
    const std::size_t last = std::min(end, first + kLanes);
    int n = 0;
    for (std::size_t k = first; k < last; ++k) {
      share[k - first] = 0.0;
      const std::uint32_t i = contacts_.i[k], j = contacts_.j[k];
      const Vec3 d = particles_.position[i] - particles_.position[j];
      const double ri = particles_.radius[i], rj = particles_.radius[j];
      const double d2 = d.squaredNorm();
      const std::int32_t bond = contacts_.bond[k];
      const bool is_off =
          !bonded_contact && bond >= 0 &&
          bonds_.status[static_cast<std::size_t>(bond)] == store::BondStatus::intact;
      if (is_off || !(d2 < (ri + rj) * (ri + rj)) || !(d2 > 0)) {
        // Apart (most rows): nothing to compute; a contact that just ended is cleared, and
        // what it held is released.
        if (contacts_.overlap[k] > 0 || contacts_.energy[k] != 0) {
          share[k - first] = contacts_.energy[k];
          contacts_.tangential_spring[k].setZero(), contacts_.normal_force[k] = 0.0;
          contacts_.force[k].setZero(), contacts_.torque_i[k].setZero();
          contacts_.torque_j[k].setZero(), contacts_.rolling[k] = 0.0;
          contacts_.energy[k] = 0.0;
        }
        contacts_.overlap[k] = 0.0;
        continue;
      }
      contact::ContactLanes::set_row(lanes.d, n, d);
      lanes.ri[n] = ri, lanes.rj[n] = rj;
      row[n++] = static_cast<std::uint32_t>(k);
    }
    if (n > 0) {
      load_contact_lanes(lanes, n, row);
      contact::update_contact_lanes(lanes, n, increment_dt_, dt_);
      store_contact_lanes(lanes, n, row);
      for (int l = 0; l < n; ++l)
        share[row[l] - first] = lanes.dissipated[l];
    }
    for (std::size_t k = first; k < last; ++k)
      dissipated += share[k - first];
  }
  part_.contact[blk] = dissipated;
}

void Simulation::load_contact_lanes(contact::ContactLanes& lanes, int n,
                                    const std::uint32_t* row) const {
  using contact::ContactLanes;
  for (int l = 0; l < n; ++l) {
    const std::uint32_t k = row[l], i = contacts_.i[k], j = contacts_.j[k];
    ContactLanes::set_row(lanes.vi, l, motion_.velocity[i]);
    ContactLanes::set_row(lanes.vj, l, motion_.velocity[j]);
    ContactLanes::set_row(lanes.wi, l, motion_.angular_velocity[i]);
    ContactLanes::set_row(lanes.wj, l, motion_.angular_velocity[j]);
    // Two driven particles have no finite reduced mass: no dashpot acts between them.
    const double m_star = contact::effective(dashpot_mass(i), dashpot_mass(j));
    lanes.m_star[l] = std::isinf(m_star) ? 0.0 : m_star;
    lanes.r_star[l] = contact::effective(lanes.ri[l], lanes.rj[l]);
    lanes.load_pair(l, materials_.pair(particles_.material[i], particles_.material[j]));
    ContactLanes::set_row(lanes.spring, l, contacts_.tangential_spring[k]);
    ContactLanes::set_row(lanes.old_force, l, contacts_.force[k]);
    lanes.old_energy[l] = contacts_.energy[k];
  }
}

void Simulation::store_contact_lanes(const contact::ContactLanes& lanes, int n,
                                     const std::uint32_t* row) {
  using contact::ContactLanes;
  for (int l = 0; l < n; ++l) {
    const std::uint32_t k = row[l];
    contacts_.tangential_spring[k] = ContactLanes::row(lanes.spring, l);
    contacts_.overlap[k] = lanes.overlap[l], contacts_.normal_force[k] = lanes.normal_force[l];
    contacts_.force[k] = ContactLanes::row(lanes.force, l);
    contacts_.torque_i[k] = ContactLanes::row(lanes.torque_i, l);
    contacts_.torque_j[k] = ContactLanes::row(lanes.torque_j, l);
    contacts_.rolling[k] = lanes.rolling[l], contacts_.energy[k] = lanes.energy[l];
  }
}

void Simulation::tool_contact_block(std::size_t blk, std::size_t begin, std::size_t end) {
  double dissipated = 0.0;
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t p = tool_contacts_.particle[k];
    const tool::Tool& tool = tools_[tool_contacts_.tool[k]];
    const Vec3& x = particles_.position[p];
    const double r = particles_.radius[p];
    const tool::SurfacePoint s = tool.closest(x);
    const double overlap = r - s.distance;
    const Vec3 old_force = tool_contacts_.force[k];
    const double old_energy = tool_contacts_.energy[k];
    if (!(overlap > 0)) {
      tool_contacts_.tangential_spring[k].setZero();
      tool_contacts_.overlap[k] = overlap, tool_contacts_.normal_force[k] = 0.0;
      tool_contacts_.force[k].setZero(), tool_contacts_.torque[k].setZero();
      tool_contacts_.rolling[k] = 0.0, tool_contacts_.energy[k] = 0.0;
      dissipated += old_energy;
      continue;
    }
    const Vec3& n = s.normal;
    const Vec3 arm = -(r - 0.5 * overlap) * n;
    const Vec3 point = x + arm;
    const Vec3& w = motion_.angular_velocity[p];
    const Vec3 v = motion_.velocity[p] + w.cross(arm) - tool.velocity_at(point);
    const auto& pair = materials_.pair(particles_.material[p], tool.material());
    const double m = dashpot_mass(p);
    // A driven particle against a tool: both infinitely heavy, no dashpot can act.
    contact::ContactKinematics kin{r, std::isinf(m) ? 0.0 : m, overlap, n, v};
    contact::ContactState state{tool_contacts_.tangential_spring[k]};
    const contact::ContactForces f = contact::hertz_mindlin(pair, kin, increment_dt_, state);
    const double energy = contact_energy(f, overlap, state.tangential_spring);
    dissipated += -0.5 * (old_force + f.force).dot(v) * dt_ - (energy - old_energy);
    tool_contacts_.tangential_spring[k] = state.tangential_spring;
    tool_contacts_.overlap[k] = overlap, tool_contacts_.normal_force[k] = f.normal_force;
    tool_contacts_.force[k] = f.force, tool_contacts_.torque[k] = arm.cross(f.force);
    tool_contacts_.rolling[k] = pair.rolling_friction * f.normal_force;
    tool_contacts_.point[k] = point, tool_contacts_.energy[k] = energy;
  }
  part_.tool[blk] = dissipated;
}

double Simulation::gather_block(std::size_t begin, std::size_t end) {
  // The side of an entry picks a sign and a torque column rather than a branch (its pattern
  // changes from particle to particle): f + (−1)·F is f − F, bit for bit.
  const Vec3* bond_torque[2] = {bond_state_.torque_i.data(), bond_state_.torque_j.data()};
  const Vec3* contact_torque[2] = {contacts_.torque_i.data(), contacts_.torque_j.data()};
  double rolled = 0.0;
  for (std::size_t p = begin; p < end; ++p) {
    const bool driven = motion_.driver[p] >= 0;
    Vec3 f = driven ? Vec3(Vec3::Zero())
                    : Vec3(particles_.mass[p] * settings_.gravity + motion_.external_force[p]);
    Vec3 t = Vec3::Zero();
    double capacity = 0.0;  // Σ μr fn R of the rolling torques, all along the particle's spin
    const double r = particles_.radius[p];
    for (std::uint32_t e = bond_offset_[p]; e < bond_offset_[p + 1]; ++e) {
      const std::uint32_t k = bond_entry_[e] >> 1, side = bond_entry_[e] & 1U;
      f += kSideSign[side] * bond_state_.force_i[k], t += bond_torque[side][k];
    }
    for (std::uint32_t e = contact_offset_[p]; e < contact_offset_[p + 1]; ++e) {
      const std::uint32_t k = contact_entry_[e] >> 1, side = contact_entry_[e] & 1U;
      if (!(contacts_.overlap[k] > 0)) continue;  // apart (most rows): the row holds zeros
      f += kSideSign[side] * contacts_.force[k], t += contact_torque[side][k];
      if (const double c = contacts_.rolling[k]; c > 0)
        capacity += c * (r - 0.5 * contacts_.overlap[k]);
    }
    for (std::uint32_t e = tool_offset_[p]; e < tool_offset_[p + 1]; ++e) {
      const std::uint32_t k = tool_entry_[e] >> 1;
      f += tool_contacts_.force[k], t += tool_contacts_.torque[k];
      if (const double c = tool_contacts_.rolling[k]; c > 0)
        capacity += c * (r - 0.5 * tool_contacts_.overlap[k]);
    }
    if (capacity > 0 && !(driven && grips_[motion_.driver[p]].holds_spin)) {
      // The spin before (ω at the half step) and after the step's two half kicks.
      const Vec3& w = motion_.angular_velocity[p];
      const double ii = motion_.inverse_inertia[p];
      const Vec3 rolling = contact::rolling_torque(capacity, w, t, ii, dt_);
      t += rolling;
      rolled -= rolling.dot(w + 0.5 * dt_ * ii * t) * dt_;
    }
    motion_.force[p] = f, motion_.torque[p] = t;
  }
  return rolled;
}

void Simulation::sensor_pass(bool accumulate_work) {
  tool_old_force_.resize(tools_.size()), tool_old_torque_.resize(tools_.size());
  for (std::size_t t = 0; t < tools_.size(); ++t) {
    tool::ToolSensor& s = tools_[t].sensor();
    tool_old_force_[t] = s.force, tool_old_torque_[t] = s.torque;
    s.force.setZero(), s.torque.setZero(), s.n_contacts = 0;
  }
  for (std::size_t k = 0; k < tool_contacts_.size(); ++k) {
    if (!(tool_contacts_.overlap[k] > 0)) continue;
    tool::Tool& tool = tools_[tool_contacts_.tool[k]];
    tool::ToolSensor& s = tool.sensor();
    const Vec3 f = -tool_contacts_.force[k];
    s.force += f;
    s.torque += (tool_contacts_.point[k] - tool.position()).cross(f);
    ++s.n_contacts;
  }
  for (Grip& g : grips_) {
    const Vec3 old = g.reaction;
    g.reaction.setZero();
    for (const std::uint32_t p : g.particles)
      g.reaction += motion_.force[p];
    if (accumulate_work) {
      const double w = -0.5 * dt_ * g.velocity.dot(old + g.reaction);
      g.work += w, accumulated_.grip_work += w;
    }
  }
  if (!accumulate_work) return;
  for (std::size_t t = 0; t < tools_.size(); ++t) {
    tool::Tool& tool = tools_[t];
    tool::ToolSensor& s = tool.sensor();
    const double w = -0.5 * dt_ *
                     (tool.motion().velocity.dot(tool_old_force_[t] + s.force) +
                      tool.motion().angular_velocity.dot(tool_old_torque_[t] + s.torque));
    s.work += w, accumulated_.tool_work += w;
  }
}

}  // namespace stalk::sim
