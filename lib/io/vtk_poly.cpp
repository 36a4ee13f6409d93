#include "io/vtk_poly.h"

#include <fmt/format.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>

#include "io/atomic_file.h"

namespace stalk::io {

std::string pvd_text(const std::vector<PvdEntry>& entries) {
  std::string t =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
      "byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& e : entries)
    t += fmt::format(
        "    <DataSet timestep=\"{:.9g}\" group=\"\" part=\"{}\" file=\"{}\" "
        "name=\"{}\"/>\n",
        e.time, e.part, e.file, e.name);
  return t + "  </Collection>\n</VTKFile>\n";
}

void add_names(vtkFieldData* field, const char* name, const std::vector<std::string>& names) {
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  for (const auto& n : names)
    a->InsertNextValue(n);
  field->AddArray(a);
}

void add_name_tables(vtkPolyData* poly, const NameTables& names) {
  add_names(poly->GetFieldData(), "material_names", names.materials);
  add_names(poly->GetFieldData(), "layer_names", names.layers);
  add_names(poly->GetFieldData(), "section_names", names.sections);
  add_names(poly->GetFieldData(), "family_names", names.families);
}

void add_field_value(vtkFieldData* field, const char* name, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  field->AddArray(a);
}

vtkSmartPointer<vtkPoints> make_points(const std::vector<base::Vec3>& positions) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(positions.size()));
  for (std::size_t k = 0; k < positions.size(); ++k)
    points->SetPoint(static_cast<vtkIdType>(k), positions[k].data());
  return points;
}

vtkSmartPointer<vtkCellArray> vertex_cells(std::size_t n) {
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->AllocateExact(static_cast<vtkIdType>(n), static_cast<vtkIdType>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const auto id = static_cast<vtkIdType>(k);
    verts->InsertNextCell(1, &id);
  }
  return verts;
}

vtkSmartPointer<vtkCellArray> line_cells(const std::vector<std::uint32_t>& i,
                                         const std::vector<std::uint32_t>& j) {
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->AllocateExact(static_cast<vtkIdType>(i.size()), 2 * static_cast<vtkIdType>(i.size()));
  for (std::size_t k = 0; k < i.size(); ++k) {
    const vtkIdType ends[2] = {static_cast<vtkIdType>(i[k]), static_cast<vtkIdType>(j[k])};
    lines->InsertNextCell(2, ends);
  }
  return lines;
}

vtkSmartPointer<vtkPolyData> particle_poly(const store::ParticleStore& ps, vtkPoints* points) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(vertex_cells(ps.size()));
  auto* pd = poly->GetPointData();
  add_computed<vtkIntArray>(pd, "id", ps.size(), [](std::size_t k) { return k; });
  add_array<vtkDoubleArray>(pd, "radius", ps.radius);
  add_array<vtkIntArray>(pd, "material", ps.material);
  add_array<vtkIntArray>(pd, "layer", ps.layer);
  add_array<vtkIntArray>(pd, "section", ps.section);
  pd->SetActiveScalars("layer");
  return poly;
}

vtkSmartPointer<vtkPolyData> bond_poly(const store::BondStore& bs, vtkPoints* points) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(line_cells(bs.i, bs.j));
  auto* cd = poly->GetCellData();
  add_array<vtkIntArray>(cd, "family", bs.family);
  add_array<vtkIntArray>(cd, "status", bs.status);
  return poly;
}

void write_poly(vtkPolyData* poly, const std::filesystem::path& path) {
  write_atomic_with(path, [&](const std::filesystem::path& tmp) {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(tmp.c_str());
    w->SetInputData(poly);
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    w->SetCompressorTypeToZLib();
    return w->Write() == 1;
  });
}

}  // namespace stalk::io
