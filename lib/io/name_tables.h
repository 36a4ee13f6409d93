// The names that the integer columns of the VTK files refer to, written beside them as field
// data (material_names, layer_names, section_names, family_names) so that ParaView users can
// read an index back as a name.
#pragma once

#include <string>
#include <vector>

#include "specimen/specimen.h"

namespace stalk::io {

struct NameTables {
  std::vector<std::string> materials;  ///< by ParticleStore::material
  std::vector<std::string> layers;     ///< by ParticleStore::layer
  std::vector<std::string> sections;   ///< by store::SectionKind
  std::vector<std::string> families;   ///< by BondStore::family
};

/// The section names, in the order of store::SectionKind.
inline std::vector<std::string> section_names() {
  return {"internode", "node"};
}

/// The tables of a built specimen.
inline NameTables name_tables(const specimen::Specimen& s) {
  NameTables t{{}, s.layer_names, section_names(), {}};
  for (const auto& m : s.spec.materials)
    t.materials.push_back(m.name);
  for (const auto& f : s.families)
    t.families.push_back(f.name);
  return t;
}

}  // namespace stalk::io
