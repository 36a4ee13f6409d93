#include "io/vtk_specimen.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>

#include "io/atomic_file.h"
#include "io/vtk_poly.h"

namespace stalk::io {

void write_specimen_vtk(const specimen::Specimen& s, const std::filesystem::path& folder) {
  const auto& ps = s.particles;
  const auto& bs = s.bonds;
  const auto points = make_points(ps.position);
  const NameTables names = name_tables(s);

  const auto particles = particle_poly(ps, points);
  auto* pd = particles->GetPointData();
  add_array<vtkDoubleArray>(pd, "contact_radius", ps.contact_radius);
  add_array<vtkDoubleArray>(pd, "mass", ps.mass);
  add_array<vtkIntArray>(pd, "ring", ps.ring);
  add_array<vtkIntArray>(pd, "station", ps.station);
  add_name_tables(particles, names);

  const auto bonds = bond_poly(bs, points);
  auto* cd = bonds->GetCellData();
  add_array<vtkDoubleArray>(cd, "bond_radius", bs.radius);
  add_array<vtkDoubleArray>(cd, "normal_stiffness", bs.normal_stiffness);
  add_array<vtkDoubleArray>(cd, "shear_stiffness", bs.shear_stiffness);
  add_array<vtkDoubleArray>(cd, "critical_normal_stress", bs.critical_normal_stress);
  add_array<vtkDoubleArray>(cd, "critical_shear_stress", bs.critical_shear_stress);
  cd->SetActiveScalars("family");
  add_name_tables(bonds, names);

  write_poly(particles, folder / "particles.vtp");
  write_poly(bonds, folder / "bonds.vtp");
  write_atomic(folder / "specimen.pvd",
               pvd_text({{0.0, 0, "particles.vtp", "particles"}, {0.0, 1, "bonds.vtp", "bonds"}}));
}

}  // namespace stalk::io
