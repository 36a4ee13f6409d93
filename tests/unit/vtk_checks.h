// Helpers of the VTK output tests: files read back through VTK's own XML readers and parser, as
// ParaView reads them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include "support.h"

namespace stalk::test {

inline vtkSmartPointer<vtkPolyData> read_poly(const std::filesystem::path& file) {
  INFO("reading " << file);
  REQUIRE(std::filesystem::is_regular_file(file));
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  REQUIRE(reader->GetErrorCode() == 0);
  return vtkSmartPointer<vtkPolyData>(reader->GetOutput());
}

/// One DataSet entry of a .pvd collection.
struct PvdDataSet {
  double timestep = 0.0;
  int part = 0;
  std::string file;
};

/// The DataSet entries of a .pvd file, parsed by VTK's XML parser.
inline std::vector<PvdDataSet> read_pvd(const std::filesystem::path& file) {
  INFO("reading " << file);
  vtkSmartPointer<vtkXMLDataElement> root;
  root.TakeReference(vtkXMLUtilities::ReadElementFromFile(file.c_str()));
  REQUIRE(root != nullptr);
  CHECK(std::string(root->GetAttribute("type")) == "Collection");
  vtkXMLDataElement* list = root->FindNestedElementWithName("Collection");
  REQUIRE(list != nullptr);
  std::vector<PvdDataSet> sets;
  for (int k = 0; k < list->GetNumberOfNestedElements(); ++k) {
    vtkXMLDataElement* entry = list->GetNestedElement(k);
    CHECK(std::string(entry->GetName()) == "DataSet");
    sets.push_back({std::stod(entry->GetAttribute("timestep")),
                    std::stoi(entry->GetAttribute("part")), entry->GetAttribute("file")});
  }
  return sets;
}

}  // namespace stalk::test
