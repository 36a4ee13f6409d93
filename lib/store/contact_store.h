// Contact columns: the candidate pairs of the neighbour list with their history. A row exists
// for every pair whose contact spheres come within the Verlet skin; it carries a force only
// while the physical spheres overlap. Rows are sorted by (i, j), i < j, and rebuilt with the
// neighbour list; the history of a pair that stays a candidate is carried over.
//
// Particle pairs (ContactStore), index = contact id:
//   i, j               uint32  particle ids, i < j
//   bond               int32   bond id of the pair, -1 when not bonded
//   tangential_spring  Vec3    m    δt, Mindlin spring in the contact plane   (history)
//   overlap            double  m    δn of the last step (≤ 0: not touching)
//   normal_force       double  N    fn of the last step
//   force              Vec3    N    on i (on j: −force)
//   torque_i, torque_j Vec3    N·m  of the force about each centre (arm × force)
//   rolling            double  N    μr fn, the rolling capacity per metre of arm (last step)
//   energy             double  J    stored: 8/15 E* √R* δ^(5/2) + ½ St |δt|²
//
// Particle–tool pairs (ToolContactStore), index = tool contact id, sorted by (tool, particle):
//   tool               uint16  tool index
//   particle           uint32
//   tangential_spring  Vec3    m    (history)
//   overlap            double  m
//   normal_force       double  N
//   force              Vec3    N    on the particle (on the tool: −force)
//   torque             Vec3    N·m  of the force on the particle, about its centre
//   rolling            double  N    μr fn, as for particle pairs
//   point              Vec3    m    contact point (middle of the overlap)
//   energy             double  J    stored, as for particle pairs
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/vec3.h"

namespace stalk::store {

struct ContactStore {
  std::vector<std::uint32_t> i;
  std::vector<std::uint32_t> j;
  std::vector<std::int32_t> bond;
  std::vector<base::Vec3> tangential_spring;
  std::vector<double> overlap;
  std::vector<double> normal_force;
  std::vector<base::Vec3> force;
  std::vector<base::Vec3> torque_i;
  std::vector<base::Vec3> torque_j;
  std::vector<double> rolling;
  std::vector<double> energy;

  std::size_t size() const { return i.size(); }

  void reserve(std::size_t n) {
    i.reserve(n), j.reserve(n), bond.reserve(n), tangential_spring.reserve(n), overlap.reserve(n);
    normal_force.reserve(n), force.reserve(n), torque_i.reserve(n), torque_j.reserve(n);
    rolling.reserve(n), energy.reserve(n);
  }
  void clear() {
    i.clear(), j.clear(), bond.clear(), tangential_spring.clear(), overlap.clear();
    normal_force.clear(), force.clear(), torque_i.clear(), torque_j.clear(), rolling.clear();
    energy.clear();
  }
  /// Appends a row that carries row k of `from`'s history and last loads.
  void push_copy(const ContactStore& from, std::size_t k, std::int32_t bond_id) {
    i.push_back(from.i[k]), j.push_back(from.j[k]), bond.push_back(bond_id);
    tangential_spring.push_back(from.tangential_spring[k]), overlap.push_back(from.overlap[k]);
    normal_force.push_back(from.normal_force[k]), force.push_back(from.force[k]);
    torque_i.push_back(from.torque_i[k]), torque_j.push_back(from.torque_j[k]);
    rolling.push_back(from.rolling[k]), energy.push_back(from.energy[k]);
  }
  /// Appends a fresh row.
  void push_new(std::uint32_t a, std::uint32_t b, std::int32_t bond_id) {
    const base::Vec3 zero = base::Vec3::Zero();
    i.push_back(a), j.push_back(b), bond.push_back(bond_id), tangential_spring.push_back(zero);
    overlap.push_back(0.0), normal_force.push_back(0.0), force.push_back(zero);
    torque_i.push_back(zero), torque_j.push_back(zero), rolling.push_back(0.0);
    energy.push_back(0.0);
  }
};

struct ToolContactStore {
  std::vector<std::uint16_t> tool;
  std::vector<std::uint32_t> particle;
  std::vector<base::Vec3> tangential_spring;
  std::vector<double> overlap;
  std::vector<double> normal_force;
  std::vector<base::Vec3> force;
  std::vector<base::Vec3> torque;
  std::vector<double> rolling;
  std::vector<base::Vec3> point;
  std::vector<double> energy;

  std::size_t size() const { return particle.size(); }

  void reserve(std::size_t n) {
    tool.reserve(n), particle.reserve(n), tangential_spring.reserve(n), overlap.reserve(n);
    normal_force.reserve(n), force.reserve(n), torque.reserve(n), rolling.reserve(n);
    point.reserve(n), energy.reserve(n);
  }
  void clear() {
    tool.clear(), particle.clear(), tangential_spring.clear(), overlap.clear();
    normal_force.clear(), force.clear(), torque.clear(), rolling.clear(), point.clear();
    energy.clear();
  }
  void push_copy(const ToolContactStore& from, std::size_t k) {
    tool.push_back(from.tool[k]), particle.push_back(from.particle[k]);
    tangential_spring.push_back(from.tangential_spring[k]), overlap.push_back(from.overlap[k]);
    normal_force.push_back(from.normal_force[k]), force.push_back(from.force[k]);
    torque.push_back(from.torque[k]), rolling.push_back(from.rolling[k]);
    point.push_back(from.point[k]), energy.push_back(from.energy[k]);
  }
  void push_new(std::uint16_t t, std::uint32_t p) {
    const base::Vec3 zero = base::Vec3::Zero();
    tool.push_back(t), particle.push_back(p), tangential_spring.push_back(zero);
    overlap.push_back(0.0), normal_force.push_back(0.0), force.push_back(zero);
    torque.push_back(zero), rolling.push_back(0.0), point.push_back(zero);
    energy.push_back(0.0);
  }
};

}  // namespace stalk::store
