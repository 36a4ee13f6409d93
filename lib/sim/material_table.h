// The materials of a simulation (specimen materials first, then tool materials) and the
// Hertz–Mindlin parameters of every pair of them, made once (DESIGN §5).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "contact/hertz_mindlin.h"
#include "material/material.h"

namespace stalk::sim {

struct MaterialTable {
  std::vector<material::Material> materials;
  std::vector<contact::HertzMindlinPair> pairs;  ///< n × n, symmetric
  std::vector<std::uint8_t> defined;             ///< n × n: the pair had parameters

  std::size_t size() const { return materials.size(); }
  const contact::HertzMindlinPair& pair(int a, int b) const {
    return pairs[static_cast<std::size_t>(a) * materials.size() + static_cast<std::size_t>(b)];
  }
  bool has_pair(int a, int b) const {
    return defined[static_cast<std::size_t>(a) * materials.size() + static_cast<std::size_t>(b)];
  }
  /// std::invalid_argument naming both materials when the pair had no parameters.
  void require_pair(int a, int b) const;
  /// The first pair (a of `first`, b of `second`) without parameters, if any.
  std::optional<std::pair<int, int>> missing_pair(const std::vector<int>& first,
                                                  const std::vector<int>& second) const;
  /// Index of a material by name, or -1.
  int index(const std::string& name) const;
};

/// The distinct material indices of a material column, in order of first appearance.
std::vector<int> used_materials(const std::vector<std::uint16_t>& material);

/// Pairs from the interaction list (names in either order). Pairs the list lacks are left
/// undefined; the simulation requires the pairs that can meet.
MaterialTable make_material_table(std::vector<material::Material> materials,
                                  const std::vector<material::InteractionPair>& interactions,
                                  contact::DampingForm damping = contact::DampingForm::edem);

}  // namespace stalk::sim
