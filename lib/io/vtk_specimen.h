// VTK XML output of a specimen, for ParaView:
//   particles.vtp  points with vertex cells; point arrays id, radius, contact_radius, mass,
//                  material, layer, section, ring, station
//   bonds.vtp      the same points, one line cell per bond; cell arrays family, bond_radius,
//                  normal_stiffness, shear_stiffness, critical_normal_stress,
//                  critical_shear_stress, status (0 none, 1 intact, 2 broken)
//   specimen.pvd   a collection of both (part 0 particles, part 1 bonds)
// Both .vtp files carry the name tables as field data (material_names, layer_names,
// section_names, family_names), so indices can be read back as names. Every file is written
// atomically.
#pragma once

#include <filesystem>

#include "specimen/specimen.h"

namespace stalk::io {

/// Writes particles.vtp, bonds.vtp and specimen.pvd into `folder` (which must exist).
void write_specimen_vtk(const specimen::Specimen& s, const std::filesystem::path& folder);

}  // namespace stalk::io
