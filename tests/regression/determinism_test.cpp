// The same YAML always gives the same specimen, bit for bit (DESIGN §4).
#include <cstring>

#include "io/vtk_specimen.h"
#include "support.h"

using namespace stalk;

namespace {

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST_CASE("building twice gives identical columns and identical files", "[regression]") {
  const auto doc = test::specimen_document(
      "tomato_shear_80mm.yaml",
      {"bonds.scatter.stiffness_range=0.1", "bonds.scatter.strength_weibull_modulus=8"});
  const auto a = test::build_document(doc);
  // A build in between with other parameters must not disturb the next one.
  test::build_document(test::specimen_document("tomato_compress_radial_20mm.yaml"));
  const auto b = test::build_document(doc);
  CHECK(same_bytes(a.particles.position, b.particles.position));
  CHECK(same_bytes(a.particles.mass, b.particles.mass));
  CHECK(same_bytes(a.particles.ring, b.particles.ring));
  CHECK(same_bytes(a.bonds.i, b.bonds.i));
  CHECK(same_bytes(a.bonds.j, b.bonds.j));
  CHECK(same_bytes(a.bonds.family, b.bonds.family));
  CHECK(same_bytes(a.bonds.radius, b.bonds.radius));
  CHECK(same_bytes(a.bonds.normal_stiffness, b.bonds.normal_stiffness));
  CHECK(same_bytes(a.bonds.critical_shear_stress, b.bonds.critical_shear_stress));

  const auto root = test::fresh_folder("determinism");
  for (const char* sub : {"a", "b"})
    std::filesystem::create_directories(root / sub);
  io::write_specimen_vtk(a, root / "a");
  io::write_specimen_vtk(b, root / "b");
  for (const char* f : {"particles.vtp", "bonds.vtp", "specimen.pvd"}) {
    INFO(f);
    CHECK(test::file_text(root / "a" / f) == test::file_text(root / "b" / f));
  }
}
