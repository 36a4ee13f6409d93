// Energy bookkeeping of a run (DESIGN §7). Stored energies are evaluated from the state;
// work and dissipation are accumulated every step. With every term counted,
//   balance = kinetic + bond_strain + contact_strain + potential − tool_work − grip_work
//             + dissipated_contact + dissipated_damping + dissipated_bond_damping + broken_bonds
// stays at its initial value up to the integration error.
//
// Terms:
//   kinetic          Σ ½ m v² + ½ I ω² (inertia as scaled by density scaling)
//   bond_strain      Σ fn²/(2 Sn A) + |Fs|²/(2 St A) + Mt²/(2 St J) + |Mb|²/(2 Sn I), intact bonds
//   contact_strain   Σ 8/15 E* √R* δ^(5/2) + ½ St |δt|² over touching pairs and tool contacts
//   potential        −Σ m g·x (true mass)
//   tool_work        Σ over steps of (v_tool, ω_tool) · (−sensor force, −sensor torque) Δt,
//                    trapezoidal in the loads
//   grip_work        the same for the drive of each grip, reaction summed over its particles
//   dissipated_contact   per contact: work of the relative motion on it minus the change of
//                        its stored energy (dashpots and Coulomb slip); per particle: the
//                        work of its rolling torque over the step (docs/theory.md §16)
//   dissipated_damping   local damping, α Σ |F_c| |v_c| Δt per half step
//   dissipated_bond_damping  bond dashpots, −F_d · v Δt
//   broken_bonds     the strain energy a bond held when it broke
#pragma once

namespace stalk::sim {

struct Energy {
  double kinetic = 0.0;
  double bond_strain = 0.0;
  double contact_strain = 0.0;
  double potential = 0.0;
  double tool_work = 0.0;
  double grip_work = 0.0;
  double dissipated_contact = 0.0;
  double dissipated_damping = 0.0;
  double dissipated_bond_damping = 0.0;
  double broken_bonds = 0.0;

  double external_work() const { return tool_work + grip_work; }
  double dissipated() const {
    return dissipated_contact + dissipated_damping + dissipated_bond_damping + broken_bonds;
  }
  double balance() const {
    return kinetic + bond_strain + contact_strain + potential - external_work() + dissipated();
  }
};

}  // namespace stalk::sim
