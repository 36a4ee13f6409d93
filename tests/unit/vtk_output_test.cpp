// The VTK files read back through VTK's own XML readers, as ParaView reads them.
#include <filesystem>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLGenericDataObjectReader.h>

#include "io/vtk_specimen.h"
#include "vtk_checks.h"

using namespace stalk;

using test::read_poly;

TEST_CASE("specimen VTK files read back with the expected counts and arrays", "[io][vtk]") {
  const auto s = test::build_document(test::specimen_document("tomato_shear_80mm.yaml"));
  const auto dir = test::fresh_folder("vtk");
  io::write_specimen_vtk(s, dir);

  const auto particles = read_poly(dir / "particles.vtp");
  REQUIRE(particles->GetNumberOfPoints() == static_cast<vtkIdType>(s.particles.size()));
  CHECK(particles->GetNumberOfVerts() == static_cast<vtkIdType>(s.particles.size()));
  for (const char* name : {"id", "radius", "contact_radius", "mass", "material", "layer", "section",
                           "ring", "station"}) {
    INFO(name);
    auto* a = particles->GetPointData()->GetArray(name);
    REQUIRE(a != nullptr);
    CHECK(a->GetNumberOfTuples() == particles->GetNumberOfPoints());
  }
  const vtkIdType probe = 1234;
  double x[3];
  particles->GetPoint(probe, x);
  CHECK(x[0] == s.particles.position[probe].x());
  CHECK(x[2] == s.particles.position[probe].z());
  CHECK(particles->GetPointData()->GetArray("ring")->GetTuple1(probe) == s.particles.ring[probe]);
  CHECK(particles->GetPointData()->GetArray("station")->GetTuple1(probe) ==
        s.particles.station[probe]);
  // Every categorical column matches, value for value.
  const auto& ps = s.particles;
  auto* pd = particles->GetPointData();
  for (std::size_t k = 0; k < ps.size(); k += 37) {
    const auto id = static_cast<vtkIdType>(k);
    CHECK(pd->GetArray("material")->GetTuple1(id) == ps.material[k]);
    CHECK(pd->GetArray("layer")->GetTuple1(id) == ps.layer[k]);
    CHECK(pd->GetArray("section")->GetTuple1(id) == static_cast<int>(ps.section[k]));
    CHECK(pd->GetArray("ring")->GetTuple1(id) == ps.ring[k]);
    CHECK(pd->GetArray("station")->GetTuple1(id) == ps.station[k]);
    CHECK(pd->GetArray("radius")->GetTuple1(id) == ps.radius[k]);
  }
  auto* materials =
      vtkStringArray::SafeDownCast(particles->GetFieldData()->GetAbstractArray("material_names"));
  REQUIRE(materials != nullptr);
  REQUIRE(materials->GetNumberOfValues() == static_cast<vtkIdType>(s.spec.materials.size()));
  for (std::size_t k = 0; k < s.spec.materials.size(); ++k)
    CHECK(materials->GetValue(static_cast<vtkIdType>(k)) == s.spec.materials[k].name);
  auto* sections =
      vtkStringArray::SafeDownCast(particles->GetFieldData()->GetAbstractArray("section_names"));
  REQUIRE(sections != nullptr);
  CHECK(sections->GetValue(0) == "internode");
  CHECK(sections->GetValue(1) == "node");
  auto* layers =
      vtkStringArray::SafeDownCast(particles->GetFieldData()->GetAbstractArray("layer_names"));
  REQUIRE(layers != nullptr);
  CHECK(layers->GetNumberOfValues() == static_cast<vtkIdType>(s.layer_names.size()));
  CHECK(layers->GetValue(0) == "bast");

  const auto bonds = read_poly(dir / "bonds.vtp");
  REQUIRE(bonds->GetNumberOfLines() == static_cast<vtkIdType>(s.bonds.size()));
  for (const char* name : {"family", "bond_radius", "normal_stiffness", "shear_stiffness",
                           "critical_normal_stress", "critical_shear_stress", "status"}) {
    INFO(name);
    auto* a = bonds->GetCellData()->GetArray(name);
    REQUIRE(a != nullptr);
    CHECK(a->GetNumberOfTuples() == bonds->GetNumberOfLines());
  }
  vtkNew<vtkIdList> ends;
  bonds->GetLines()->GetCellAtId(100, ends);
  CHECK(ends->GetId(0) == s.bonds.i[100]);
  CHECK(ends->GetId(1) == s.bonds.j[100]);
  CHECK(bonds->GetCellData()->GetArray("critical_shear_stress")->GetTuple1(100) ==
        s.bonds.critical_shear_stress[100]);
  CHECK(bonds->GetCellData()->GetArray("status")->GetTuple1(100) == 1);
  auto* families =
      vtkStringArray::SafeDownCast(bonds->GetFieldData()->GetAbstractArray("family_names"));
  REQUIRE(families != nullptr);
  CHECK(families->GetNumberOfValues() == static_cast<vtkIdType>(s.families.size()));
  for (std::size_t k = 0; k < s.families.size(); ++k)
    CHECK(families->GetValue(static_cast<vtkIdType>(k)) == s.families[k].name);

  // The .pvd collection: parsed by VTK's XML parser, each data set read by VTK's generic
  // XML reader, as ParaView does.
  const auto sets = test::read_pvd(dir / "specimen.pvd");
  REQUIRE(sets.size() == 2);
  const vtkIdType expected_points[] = {static_cast<vtkIdType>(s.particles.size()),
                                       static_cast<vtkIdType>(s.particles.size())};
  const vtkIdType expected_lines[] = {0, static_cast<vtkIdType>(s.bonds.size())};
  for (int k = 0; k < 2; ++k) {
    CHECK(sets[k].part == k);
    vtkNew<vtkXMLGenericDataObjectReader> reader;
    reader->SetFileName((dir / sets[k].file).c_str());
    reader->Update();
    auto* poly = vtkPolyData::SafeDownCast(reader->GetOutput());
    REQUIRE(poly != nullptr);
    CHECK(poly->GetNumberOfPoints() == expected_points[k]);
    CHECK(poly->GetNumberOfLines() == expected_lines[k]);
  }
  // Atomic writes leave no temporary files (target name + ".tmp" + process id) behind.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 3);
}
