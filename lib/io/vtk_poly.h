// Pieces shared by the VTK XML writers of lib/io (vtk_specimen, vtk_frames): columns as data
// arrays, name tables as field data, points with vertex or line cells, atomic .vtp writes, and
// the text of a ParaView collection (.pvd). Internal to lib/io.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <vtkCellArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "base/vec3.h"
#include "io/name_tables.h"
#include "store/bond_store.h"
#include "store/particle_store.h"

namespace stalk::io {

struct PvdEntry {
  double time = 0.0;
  int part = 0;
  std::string file;  ///< relative to the .pvd
  std::string name;
};

/// Text of a ParaView collection (.pvd) file.
std::string pvd_text(const std::vector<PvdEntry>& entries);

/// A one-component array of n tuples named `name`, tuple k = value(k).
template <class Array, class Value>
void add_computed(vtkDataSetAttributes* data, const char* name, std::size_t n, Value value) {
  vtkNew<Array> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (std::size_t k = 0; k < n; ++k)
    a->SetValue(static_cast<vtkIdType>(k), static_cast<typename Array::ValueType>(value(k)));
  data->AddArray(a);
}

/// A one-component array holding a column (enum columns are written as their values).
template <class Array, class Column>
void add_array(vtkDataSetAttributes* data, const char* name, const Column& column) {
  add_computed<Array>(data, name, column.size(), [&](std::size_t k) { return column[k]; });
}

/// A three-component double array of n tuples, tuple k = value(k) (a Vec3).
template <class Value>
void add_vectors(vtkDataSetAttributes* data, const char* name, std::size_t n, Value value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const base::Vec3 v = value(k);
    a->SetTypedTuple(static_cast<vtkIdType>(k), v.data());
  }
  data->AddArray(a);
}

inline void add_vectors(vtkDataSetAttributes* data, const char* name,
                        const std::vector<base::Vec3>& column) {
  add_vectors(data, name, column.size(), [&](std::size_t k) { return column[k]; });
}

/// A string array of field data.
void add_names(vtkFieldData* field, const char* name, const std::vector<std::string>& names);
/// The four name tables as field data (material_names, layer_names, section_names,
/// family_names).
void add_name_tables(vtkPolyData* poly, const NameTables& names);
/// A one-value double array of field data.
void add_field_value(vtkFieldData* field, const char* name, double value);

/// Double-precision points.
vtkSmartPointer<vtkPoints> make_points(const std::vector<base::Vec3>& positions);
/// One vertex cell per point 0 … n − 1.
vtkSmartPointer<vtkCellArray> vertex_cells(std::size_t n);
/// One line cell (i[k], j[k]) per k.
vtkSmartPointer<vtkCellArray> line_cells(const std::vector<std::uint32_t>& i,
                                         const std::vector<std::uint32_t>& j);

/// The particles as points (sharing `points`) with one vertex cell each and the point arrays
/// id, radius, material, layer and section; layer is the active scalar.
vtkSmartPointer<vtkPolyData> particle_poly(const store::ParticleStore& ps, vtkPoints* points);
/// The bonds as one line cell each between the particles' `points`, with the cell arrays family
/// and status.
vtkSmartPointer<vtkPolyData> bond_poly(const store::BondStore& bs, vtkPoints* points);

/// Writes `poly` as a .vtp (appended raw binary, zlib) atomically.
void write_poly(vtkPolyData* poly, const std::filesystem::path& path);

}  // namespace stalk::io
