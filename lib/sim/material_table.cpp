#include "sim/material_table.h"

#include <algorithm>
#include <stdexcept>

namespace stalk::sim {

int MaterialTable::index(const std::string& name) const {
  for (std::size_t k = 0; k < materials.size(); ++k)
    if (materials[k].name == name) return static_cast<int>(k);
  return -1;
}

void MaterialTable::require_pair(int a, int b) const {
  if (!has_pair(a, b))
    throw std::invalid_argument(
        "no interaction parameters for the pair " + materials[static_cast<std::size_t>(a)].name +
        " – " + materials[static_cast<std::size_t>(b)].name + " (add it to interactions.yaml)");
}

std::optional<std::pair<int, int>> MaterialTable::missing_pair(
    const std::vector<int>& first, const std::vector<int>& second) const {
  for (const int a : first)
    for (const int b : second)
      if (!has_pair(a, b)) return std::pair(a, b);
  return std::nullopt;
}

std::vector<int> used_materials(const std::vector<std::uint16_t>& material) {
  std::vector<int> used;
  for (const auto m : material)
    if (std::find(used.begin(), used.end(), m) == used.end()) used.push_back(m);
  return used;
}

MaterialTable make_material_table(std::vector<material::Material> materials,
                                  const std::vector<material::InteractionPair>& interactions,
                                  contact::DampingForm damping) {
  MaterialTable table;
  table.materials = std::move(materials);
  const std::size_t n = table.materials.size();
  table.pairs.resize(n * n);
  table.defined.assign(n * n, 0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a; b < n; ++b) {
      const auto& ma = table.materials[a];
      const auto& mb = table.materials[b];
      const material::InteractionPair* found = nullptr;
      for (const auto& p : interactions)
        if ((p.materials[0] == ma.name && p.materials[1] == mb.name) ||
            (p.materials[0] == mb.name && p.materials[1] == ma.name))
          found = &p;
      if (!found) continue;
      const auto pair = contact::make_pair(
          ma.shear_modulus, ma.poisson_ratio, mb.shear_modulus, mb.poisson_ratio,
          found->restitution, found->static_friction, found->rolling_friction, damping);
      table.pairs[a * n + b] = table.pairs[b * n + a] = pair;
      table.defined[a * n + b] = table.defined[b * n + a] = 1;
    }
  return table;
}

}  // namespace stalk::sim
