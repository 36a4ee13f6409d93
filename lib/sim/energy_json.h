// The energy account as JSON, for the summaries of `stalk run` and the load tests.
#pragma once

#include <nlohmann/json.hpp>

#include "sim/energy.h"

namespace stalk::sim {

inline nlohmann::json energy_json(const Energy& e) {
  return {{"kinetic", e.kinetic},
          {"bond_strain", e.bond_strain},
          {"contact_strain", e.contact_strain},
          {"potential", e.potential},
          {"tool_work", e.tool_work},
          {"grip_work", e.grip_work},
          {"dissipated_contact", e.dissipated_contact},
          {"dissipated_damping", e.dissipated_damping},
          {"dissipated_bond_damping", e.dissipated_bond_damping},
          {"broken_bonds", e.broken_bonds},
          {"balance", e.balance()}};
}

}  // namespace stalk::sim
