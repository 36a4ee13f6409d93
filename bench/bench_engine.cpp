// Engine throughput: the default specimen in three-point bending under a moving indenter, the
// identical scene that bench/yade/yade_bend.py runs in YADE (same spheres, bonds, step, number
// of steps, tool motion; bench/yade/README.md). The scene file comes from
//   bench/yade/make_scene.py out/default --out out/default/scene.json
// and is passed as STALK_BENCH_SCENE (default: out/default/scene.json). Counters:
// particle_steps/s and bond_updates/s, for 1 and 2 threads (BM_BendDefault), and the two
// thread counts interleaved in one run (BM_BendInterleaved).
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "material/material.h"
#include "sim/simulation.h"
#include "tool/shape.h"

namespace {

using namespace stalk;

struct BenchScene {
  nlohmann::json j;
  bool ok = false;
};

const BenchScene& scene() {
  static const BenchScene kScene = [] {
    BenchScene out;
    const char* env = std::getenv("STALK_BENCH_SCENE");
    std::ifstream in(env ? env : STALK_SOURCE_DIR "/out/default/scene.json");
    if (!in) return out;
    out.j = nlohmann::json::parse(in);
    out.ok = true;
    return out;
  }();
  return kScene;
}

base::Vec3 vec(const nlohmann::json& a) {
  return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
}

sim::Simulation make(const nlohmann::json& j, int threads) {
  material::Library library;
  const auto folder = std::filesystem::path(STALK_SOURCE_DIR) / "specimens";
  // The sphere material of the scene (the bast's G, ν, ρ) and steel for the boxes.
  material::Material grain = library.material("tomato_bast", folder, {}, "grain");
  grain.shear_modulus = j["shear_modulus"], grain.poisson_ratio = j["poisson_ratio"];
  grain.density = j["density"];
  const material::Material steel = library.material("steel", folder, {}, "steel");
  auto table = sim::make_material_table({grain, steel}, library.interactions(folder));
  store::ParticleStore ps;
  for (const auto& p : j["particles"]) {
    ps.position.push_back(vec(p));
    ps.radius.push_back(p[3]), ps.contact_radius.push_back(p[3]), ps.mass.push_back(p[4]);
    ps.material.push_back(0), ps.layer.push_back(0);
    ps.section.push_back(store::SectionKind::internode), ps.ring.push_back(0);
    ps.station.push_back(0);
  }
  store::BondStore bs;
  for (const auto& b : j["bonds"]) {
    bs.i.push_back(b[0]), bs.j.push_back(b[1]), bs.family.push_back(0), bs.radius.push_back(b[2]);
    bs.normal_stiffness.push_back(b[3]), bs.shear_stiffness.push_back(b[4]);
    bs.critical_normal_stress.push_back(b[5]), bs.critical_shear_stress.push_back(b[6]);
    bs.status.push_back(store::BondStatus::intact);
  }
  sim::Settings s;
  s.time_step = j["time_step"];
  s.n_threads = threads;
  sim::Simulation sim(std::move(ps), std::move(bs), std::move(table), s);
  for (const auto& box : j["boxes"]) {
    tool::Tool t(box["name"], tool::make_box(vec(box["half_extents"])), 1, vec(box["center"]));
    t.motion().velocity = vec(box["velocity"]);
    sim.add_tool(std::move(t));
  }
  return sim;
}

double indenter_force(const sim::Simulation& sim) {
  for (const auto& t : sim.tools())
    if (t.name() == "indenter") return t.sensor().force.norm();
  return 0.0;
}

void BM_BendDefault(benchmark::State& state) {
  const BenchScene& sc = scene();
  if (!sc.ok) {
    state.SkipWithError("no scene: run bench/yade/make_scene.py out/default first");
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  const long steps = sc.j["n_steps"];
  double force = 0;
  std::size_t n = 0, b = 0, broken = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::Simulation sim = make(sc.j, threads);
    state.ResumeTiming();
    sim.run(steps);
    state.PauseTiming();
    n = sim.particles().size(), b = sim.bonds().size(), broken = sim.n_broken_bonds();
    force = indenter_force(sim);
    state.ResumeTiming();
  }
  state.counters["particle_steps/s"] = benchmark::Counter(
      static_cast<double>(n) * steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bond_updates/s"] = benchmark::Counter(
      static_cast<double>(b - broken) * steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["indenter_force_N"] = force;
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_BendDefault)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// The same run once, its steps in slices of kSlice taken alternately on 1 and on 2 threads
// (the results do not depend on the thread count, so the run is BM_BendDefault's, bit for
// bit). On a host whose speed drifts over seconds, two runs one after the other can differ by
// a factor of two; slices tens of milliseconds apart see the same host, and each thread count
// sees every stage of the run. Counters: particle-steps/s on each thread count over its
// slices, and two threads over one, as the ratio of the totals and as the median of the
// ratios of neighbouring slices (each 2-thread slice's time per step against the mean of the
// 1-thread slices' on its two sides).
void BM_BendInterleaved(benchmark::State& state) {
  const BenchScene& sc = scene();
  if (!sc.ok) {
    state.SkipWithError("no scene: run bench/yade/make_scene.py out/default first");
    return;
  }
  constexpr long kSlice = 250;
  const long steps = sc.j["n_steps"];
  std::vector<double> per_step[2];  // s per step, of each slice
  long stepped[2] = {0, 0};
  double total_time[2] = {0, 0};
  double force = 0;
  std::size_t n = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::Simulation sim = make(sc.j, 1);
    state.ResumeTiming();
    per_step[0].clear(), per_step[1].clear();
    stepped[0] = stepped[1] = 0;
    total_time[0] = total_time[1] = 0;
    for (long done = 0, slice = 0; done < steps; done += kSlice, ++slice) {
      const int t = static_cast<int>(slice % 2);
      const long m = std::min(kSlice, steps - done);
      sim.set_threads(t + 1);
      const auto start = std::chrono::steady_clock::now();
      sim.run(m);
      stepped[t] += m;
      const double took =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      total_time[t] += took;
      per_step[t].push_back(took / static_cast<double>(m));
    }
    n = sim.particles().size();
    force = indenter_force(sim);
  }
  const auto rate = [&](int t) {
    return static_cast<double>(n) * static_cast<double>(stepped[t]) / total_time[t];
  };
  const double rate1 = rate(0), rate2 = rate(1);
  std::vector<double> ratios;  // slice 2k + 1 (two threads) against slices 2k and 2k + 2
  for (std::size_t k = 0; k + 1 < per_step[0].size() && k < per_step[1].size(); ++k)
    ratios.push_back(0.5 * (per_step[0][k] + per_step[0][k + 1]) / per_step[1][k]);
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  state.counters["particle_steps/s_1_thread"] = rate1;
  state.counters["particle_steps/s_2_threads"] = rate2;
  state.counters["2_over_1"] = rate2 / rate1;
  state.counters["2_over_1_median_slice"] = ratios.empty() ? 0.0 : ratios[ratios.size() / 2];
  state.counters["indenter_force_N"] = force;
}
BENCHMARK(BM_BendInterleaved)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
