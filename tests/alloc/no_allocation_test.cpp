// The step loop allocates nothing on the heap: the default specimen pressed by a moving tool
// and pulled by a grip, counted through the global operator new after a warm-up (in which the
// neighbour list reaches its working size). Exit code 0 when no allocation was seen.
#include <cstdio>

#include "config/document.h"
#include "material/material.h"
#include "sim/simulation.h"
#include "specimen/specimen.h"
#include "tool/shape.h"

#include "allocation_counter.h"

int main() {
  using namespace stalk;
  const std::filesystem::path src = STALK_SOURCE_DIR;
  material::Library library;
  auto spec = specimen::build(specimen::read_spec(
      config::Document::load_file(src / "specimens/tomato_shear_80mm.yaml"), library));
  auto materials = spec.spec.materials;
  materials.push_back(library.material("steel", src / "specimens", {}, "steel"));
  auto table = sim::make_material_table(materials, library.interactions(src / "specimens"));
  sim::Settings settings;
  settings.n_threads = 2;
  sim::Simulation sim(std::move(spec.particles), std::move(spec.bonds), std::move(table), settings);
  // A blade-like box pressing down at mid-length, and one end pulled along the axis.
  tool::Tool blade("blade", tool::make_box({7.5e-3, 10e-3, 20e-3}), 3, {0, 15.2e-3, 40e-3});
  blade.motion().velocity = {0, -1.0, 0};
  sim.add_tool(std::move(blade));
  std::vector<std::uint32_t> end;
  for (std::uint32_t p = 0; p < sim.particles().size(); ++p)
    if (sim.particles().position[p].z() > 78e-3) end.push_back(p);
  sim.add_grip("end", end, {0, 0, 0.2});
  sim.run(500);
  const long before = test::allocation_count();
  sim.run(4000);
  const long n = test::allocation_count() - before;
  std::printf("%ld heap allocations in 4000 steps (%zu rebuilds, %d tool contacts, %zu broken)\n",
              n, sim.n_rebuilds(), sim.tools()[0].sensor().n_contacts, sim.n_broken_bonds());
  if (sim.tools()[0].sensor().n_contacts == 0) {
    std::printf("the tool never touched the specimen: the check saw no contact work\n");
    return 1;
  }
  return n == 0 ? 0 : 1;
}
