// Neighbour rebuild of the step loop: new candidate pairs, history carried over, adjacency.
#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/simulation.h"

namespace stalk::sim {

namespace {

/// Per particle, its rows of (a[k], b[k]) as `row << 1 | side`, ascending (CSR).
void adjacency(std::size_t n, const std::vector<std::uint32_t>& a,
               const std::vector<std::uint32_t>* b, std::vector<std::uint32_t>& offset,
               std::vector<std::uint32_t>& entry) {
  offset.assign(n + 1, 0);
  for (std::size_t k = 0; k < a.size(); ++k) {
    ++offset[a[k] + 1];
    if (b) ++offset[(*b)[k] + 1];
  }
  for (std::size_t p = 0; p < n; ++p)
    offset[p + 1] += offset[p];
  entry.resize(offset[n]);
  for (std::size_t k = 0; k < a.size(); ++k) {
    const auto row = static_cast<std::uint32_t>(k << 1);
    entry[offset[a[k]]++] = row;
    if (b) entry[offset[(*b)[k]]++] = row | 1U;
  }
  for (std::size_t p = n; p > 0; --p)
    offset[p] = offset[p - 1];
  offset[0] = 0;
}

}  // namespace

void Simulation::build_bond_adjacency() {
  adjacency(particles_.size(), bonds_.i, &bonds_.j, bond_offset_, bond_entry_);
}

namespace {

/// Keeps a quarter of headroom in the pair buffers, so that a list that grows a little
/// between rebuilds does not reallocate inside the step loop.
template <class Store>
void reserve_headroom(Store& a, Store& b, std::size_t n) {
  const std::size_t want = n + n / 4 + 64;
  for (Store* s : {&a, &b})
    if (s->tangential_spring.capacity() < want) s->reserve(want + want / 4);
}

}  // namespace

void Simulation::rebuild() {
  const std::size_t n = particles_.size();
  verlet_.build(particles_.position, reach_, new_i_, new_j_);

  // Particle pairs, in (i, j) order; the old rows are in the same order, so one merge pass
  // finds the pairs that carry history.
  spare_contacts_.clear();
  std::size_t old = 0;
  for (std::size_t k = 0; k < new_i_.size(); ++k) {
    const std::uint32_t a = new_i_[k], b = new_j_[k];
    const auto first = bonds_.j.begin() + bond_first_[a];
    const auto last = bonds_.j.begin() + bond_first_[a + 1];
    const auto found = std::lower_bound(first, last, b);
    const std::int32_t bond =
        found != last && *found == b ? static_cast<std::int32_t>(found - bonds_.j.begin()) : -1;
    while (old < contacts_.size() &&
           std::pair(contacts_.i[old], contacts_.j[old]) < std::pair(a, b))
      ++old;
    if (old < contacts_.size() && contacts_.i[old] == a && contacts_.j[old] == b)
      spare_contacts_.push_copy(contacts_, old, bond);
    else
      spare_contacts_.push_new(a, b, bond);
  }
  std::swap(contacts_, spare_contacts_);
  reserve_headroom(contacts_, spare_contacts_, contacts_.size());
  if (new_i_.capacity() < contacts_.size() + contacts_.size() / 4 + 64) {
    new_i_.reserve(2 * contacts_.size() + 64), new_j_.reserve(2 * contacts_.size() + 64);
  }

  // Particle–tool pairs within the contact radius plus the skin, in (tool, particle) order.
  spare_tool_contacts_.clear();
  tool_position_at_build_.resize(tools_.size());
  tool_angle_since_build_.assign(tools_.size(), 0.0);
  tool_extent_.assign(tools_.size(), 0.0);
  old = 0;
  for (std::size_t t = 0; t < tools_.size(); ++t) {
    const tool::Tool& tool = tools_[t];
    tool_position_at_build_[t] = tool.position();
    for (std::uint32_t p = 0; p < n; ++p) {
      const Vec3& x = particles_.position[p];
      if (tool.closest(x).distance >= particles_.contact_radius[p] + skin_) continue;
      tool_extent_[t] = std::max(tool_extent_[t], (x - tool.position()).norm() + skin_);
      const auto key = std::pair<std::size_t, std::uint32_t>(t, p);
      while (old < tool_contacts_.size() &&
             std::pair<std::size_t, std::uint32_t>(tool_contacts_.tool[old],
                                                   tool_contacts_.particle[old]) < key)
        ++old;
      if (old < tool_contacts_.size() && tool_contacts_.tool[old] == t &&
          tool_contacts_.particle[old] == p)
        spare_tool_contacts_.push_copy(tool_contacts_, old);
      else
        spare_tool_contacts_.push_new(static_cast<std::uint16_t>(t), p);
    }
  }
  std::swap(tool_contacts_, spare_tool_contacts_);
  reserve_headroom(tool_contacts_, spare_tool_contacts_, tool_contacts_.size());

  contact_entry_.reserve(2 * contacts_.i.capacity());
  tool_entry_.reserve(tool_contacts_.particle.capacity());
  adjacency(n, contacts_.i, &contacts_.j, contact_offset_, contact_entry_);
  adjacency(n, tool_contacts_.particle, nullptr, tool_offset_, tool_entry_);
  std::copy(particles_.position.begin(), particles_.position.end(),
            motion_.position_at_build.begin());
  max_drift_sq_ = 0.0;
  size_partials();
}

}  // namespace stalk::sim
