#include "loadcase/driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "base/error.h"
#include "io/atomic_file.h"
#include "io/vtk_frames.h"
#include "loadcase/derived.h"
#include "loadcase/plot.h"
#include "loadcase/registry.h"
#include "sim/energy_json.h"
#include "sim/stability_json.h"

namespace stalk::loadcase {
namespace {

using Clock = std::chrono::steady_clock;

nlohmann::json vec(const base::Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

/// Where the bonds broke: counts by family, layer pair, section and mode, and along the axis
/// (10 equal bins over the specimen's length, from its lower end).
nlohmann::json breaks_json(const LoadCase& lc, const sim::Simulation& sim) {
  const auto& ps = sim.particles();
  const auto& bs = sim.bonds();
  nlohmann::json family = nlohmann::json::object(), layer = nlohmann::json::object();
  nlohmann::json mode = {{"tensile", 0}, {"shear", 0}};
  constexpr int n_bins = 10;
  std::vector<int> axial(n_bins, 0);
  const double z0 = lc.geometry.lower.z(), length = std::max(lc.geometry.length(), 1e-12);
  const auto name_of = [](const std::vector<std::string>& names, std::size_t k) {
    return k < names.size() ? names[k] : std::to_string(k);
  };
  for (const sim::BreakEvent& e : sim.breaks()) {
    const std::uint32_t b = e.bond;
    const std::string f = name_of(lc.family_names, bs.family[b]);
    family[f] = family.value(f, 0) + 1;
    std::string a = name_of(lc.layer_names, ps.layer[bs.i[b]]);
    std::string c = name_of(lc.layer_names, ps.layer[bs.j[b]]);
    if (c < a) std::swap(a, c);
    const std::string pair = a == c ? a : a + "+" + c;
    layer[pair] = layer.value(pair, 0) + 1;
    mode[e.mode == 1 ? "tensile" : "shear"] =
        mode[e.mode == 1 ? "tensile" : "shear"].get<int>() + 1;
    const double z = 0.5 * (ps.position[bs.i[b]].z() + ps.position[bs.j[b]].z());
    const int bin = std::clamp(static_cast<int>((z - z0) / length * n_bins), 0, n_bins - 1);
    ++axial[static_cast<std::size_t>(bin)];
  }
  return {{"by_family", family},
          {"by_layer", layer},
          {"by_mode", mode},
          {"axial", {{"from", z0}, {"length", length}, {"counts", axial}}}};
}

/// The load case as resolved, defaults included (SI units).
nlohmann::json inputs_json(const LoadCase& lc, const sim::Simulation& sim) {
  const Fixture& f = lc.fixture;
  const sim::Settings& st = lc.scene.settings;
  nlohmann::json fixture = lc.kind->fixture_json(f);
  fixture["type"] = f.type;
  fixture["material"] = lc.scene.materials[static_cast<std::size_t>(f.material)].name;
  if (!f.mesh.empty()) fixture["mesh"] = f.mesh.string(), fixture["mesh_scale"] = f.mesh_scale;
  nlohmann::json tools = nlohmann::json::array();
  for (const auto& t : lc.scene.tools)
    tools.push_back({{"name", t.name},
                     {"shape", t.shape},
                     {"position", vec(t.position)},
                     {"velocity", vec(t.velocity)}});
  nlohmann::json grips = nlohmann::json::array();
  for (const auto& g : lc.scene.grips)
    grips.push_back(
        {{"name", g.name}, {"particles", g.particles.size()}, {"velocity", vec(g.velocity)}});
  return {{"name", lc.name},
          {"description", lc.description},
          {"file", lc.origin},
          {"test", lc.kind->name},
          {"specimen", lc.specimen_name},
          {"speed", lc.speed},
          {"preload", lc.preload},
          {"gap", lc.gap},
          {"position", lc.position},
          {"curve_interval", lc.curve_interval},
          {"poisson_ratio", lc.poisson_ratio},
          {"fit", {{"low", lc.fit_low}, {"high", lc.fit_high}}},
          {"fixture", fixture},
          {"tools", tools},
          {"grips", grips},
          {"stop",
           {{"displacement", lc.stop.displacement},
            {"drop_to", lc.stop.drop_to},
            {"drop_after", lc.stop.drop_after}}},
          {"frames",
           {{"interval", lc.frames.interval},
            {"on_break", lc.frames.on_break},
            {"max", lc.frames.max}}},
          {"geometry",
           {{"lower", vec(lc.geometry.lower)},
            {"upper", vec(lc.geometry.upper)},
            {"outer_diameter", lc.geometry.outer_diameter},
            {"wall", lc.geometry.wall},
            {"length", lc.geometry.length()}}},
          {"settings",
           {{"time_step", sim.time_step()},
            {"time_step_given", st.time_step > 0},
            {"rayleigh_step", sim.limits().rayleigh},
            {"bond_stable_step", sim.limits().bond_stable},
            {"gravity", vec(st.gravity)},
            {"local_damping", st.local_damping},
            {"density_scaling", st.density_scaling},
            {"bond_damping", st.bond_damping},
            {"bonded_pairs_contact", st.bonded_pairs_contact},
            {"contact_damping",
             lc.scene.damping == contact::DampingForm::edem ? "edem" : "exact_restitution"},
            {"threads", st.n_threads}}}};
}

std::string curve_csv(const Curve& c, double diameter, bool shear) {
  std::string s = "time,displacement,force,fx,fy,fz,broken,kinetic,bond_strain,external_work";
  s += shear ? ",radial_strain\n" : "\n";
  for (std::size_t k = 0; k < c.size(); ++k) {
    s += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.9g},{:.9g},{:.9g}", c.time[k],
                     c.displacement[k], c.force[k], c.fx[k], c.fy[k], c.fz[k], c.broken[k],
                     c.kinetic[k], c.bond_strain[k], c.external_work[k]);
    s += shear ? fmt::format(",{:.9g}\n", c.displacement[k] / diameter) : "\n";
  }
  return s;
}

/// The largest ratio of stored energy (kinetic + bond strain) to the energy put in (the
/// external work and the potential gravity has released since the start) over the rows, where
/// that input exceeds 1 µJ, and the displacement of that row.
struct StoredExcess {
  double potential_start = 0.0;
  double ratio = 0.0, displacement = 0.0;
};

void push_row(Curve& c, const sim::Simulation& sim, double displacement, double force,
              const base::Vec3& f, StoredExcess& excess) {
  const sim::Energy e = sim.energy();
  const double input = e.external_work() + excess.potential_start - e.potential;
  if (input > 1e-6) {
    const double ratio = (e.kinetic + e.bond_strain) / input;
    if (ratio > excess.ratio) excess.ratio = ratio, excess.displacement = displacement;
  }
  c.time.push_back(sim.time()), c.displacement.push_back(displacement), c.force.push_back(force);
  c.fx.push_back(f.x()), c.fy.push_back(f.y()), c.fz.push_back(f.z());
  c.broken.push_back(static_cast<std::int64_t>(sim.n_broken_bonds()));
  c.kinetic.push_back(e.kinetic), c.bond_strain.push_back(e.bond_strain);
  c.external_work.push_back(e.external_work());
}

io::NameTables frame_names(const LoadCase& lc) {
  io::NameTables n{{}, lc.layer_names, io::section_names(), lc.family_names};
  for (const auto& m : lc.scene.materials)
    n.materials.push_back(m.name);
  return n;
}

}  // namespace

double loading_force(const sim::Simulation& sim, const Loading& loading, base::Vec3* components) {
  const auto index = static_cast<std::size_t>(loading.index);
  const base::Vec3 load = loading.body == Loading::Body::tool ? sim.tools()[index].sensor().force
                                                              : sim.grips()[index].reaction;
  if (components != nullptr) *components = load;
  return -load.dot(loading.direction);
}

RunResult run_load_case(const LoadCase& lc, const std::filesystem::path& out,
                        const RunControl& control) {
  sim::Simulation sim = scene::make_simulation(lc.scene);
  // The moving body runs at lc.speed whatever the scene says (a rate study changes only speed).
  const base::Vec3 velocity = lc.speed * lc.loading.direction;
  const auto body = static_cast<std::size_t>(lc.loading.index);
  if (lc.loading.body == Loading::Body::tool)
    sim.tools()[body].motion().velocity = velocity;
  else
    sim.grips()[body].velocity = velocity;
  // Rows are spaced in travel, not in steps: an adaptive step changes how many steps a row takes.
  const double row_time = lc.curve_interval / lc.speed;
  double row_end = 0.0;

  const sim::Energy energy_start = sim.energy();
  const double balance_start = energy_start.balance();
  std::filesystem::create_directories(out);
  std::filesystem::remove_all(out / "frames");
  std::optional<io::FrameSeries> frames;
  if (control.frames) {
    std::filesystem::create_directories(out / "frames");
    frames.emplace(out, frame_names(lc), sim, lc.frames.max);
  }

  RunResult result;
  Curve& curve = result.curve;
  StoredExcess stored_excess;
  stored_excess.potential_start = energy_start.potential;
  bool preloaded = false;
  double travel0 = 0.0, peak = 0.0, next_frame = 0.0, last_frame = -1.0;
  std::size_t broken_at_frame = 0;
  const bool shear = lc.kind->radial_strain;
  const auto frame = [&](double displacement, const char* reason) {
    // The curve so far goes with every frame, so a long run can be watched as it goes.
    io::write_atomic(out / "curve.csv", curve_csv(curve, lc.geometry.outer_diameter, shear));
    if (!frames || frames->frames_written() >= lc.frames.max - 1) return;
    frames->write(sim, displacement, reason);
    last_frame = displacement, broken_at_frame = sim.n_broken_bonds();
  };
  const auto wall0 = Clock::now();
  const auto wall = [&] { return std::chrono::duration<double>(Clock::now() - wall0).count(); };
  std::string diverged;
  try {
    while (true) {
      // The row's force is the mean over its steps: a box filter of width curve_interval, as a
      // load cell averages; single-step DEM forces ring at the contacts' frequencies.
      base::Vec3 components = base::Vec3::Zero();
      double force = 0.0, span = 0.0;
      row_end += row_time;
      do {
        const double dt = sim.time_step();
        sim.step();
        base::Vec3 load;
        force += dt * loading_force(sim, lc.loading, &load);
        components += dt * load, span += dt;
      } while (sim.time() < row_end * (1 - 1e-12));
      force /= span;
      components /= span;
      const double travel = lc.speed * sim.time();
      if (!preloaded) {
        if (force >= lc.preload) {
          preloaded = true, travel0 = travel;
        } else if (travel > lc.gap + lc.stop.displacement) {
          result.reason =
              fmt::format("the force never reached the preload {:g} N within {:.4g} mm of travel",
                          lc.preload, 1e3 * travel);
          break;
        }
      }
      if (preloaded) {
        const double d = travel - travel0;
        push_row(curve, sim, d, force, components, stored_excess);
        peak = std::max(peak, force);
        if (d >= next_frame) {
          frame(d, curve.size() == 1 ? "preload" : "interval");
          next_frame += lc.frames.interval;
        } else if (lc.frames.on_break && sim.n_broken_bonds() > broken_at_frame &&
                   d - last_frame >= 0.1 * lc.frames.interval) {
          frame(d, "break");
        }
        if (d >= lc.stop.displacement * (1 - 1e-9)) {
          result.reason = fmt::format("displacement limit {:.4g} mm", 1e3 * lc.stop.displacement);
          break;
        }
        if (lc.stop.drop_to > 0 && peak >= lc.stop.drop_after && force < lc.stop.drop_to * peak) {
          result.reason =
              fmt::format("force fell below {:g} of the peak {:.4g} N", lc.stop.drop_to, peak);
          break;
        }
      }
      if (control.progress)
        control.progress({preloaded, travel, preloaded ? travel - travel0 : 0.0,
                          lc.stop.displacement, force, peak, sim.n_broken_bonds(), wall()});
      if (control.interrupt != nullptr && control.interrupt->load()) {
        result.status = "interrupted", result.reason = "interrupted";
        break;
      }
    }
  } catch (const base::NumericalError& e) {
    diverged = e.what();
    result.status = "diverged", result.reason = diverged;
  }
  const double seconds = wall();
  if (result.status.empty()) result.status = "finished";

  if (frames) {
    frames->write(sim, curve.size() ? curve.displacement.back() : 0.0, "end");
    frames->write_breaks(sim);
  }
  io::write_atomic(out / "curve.csv", curve_csv(curve, lc.geometry.outer_diameter, shear));

  nlohmann::json derived = nlohmann::json::object();
  if (curve.size() > 0) {
    DeriveOptions options;
    options.window_low = lc.fit_low, options.window_high = lc.fit_high;
    derived = lc.kind->derive(lc, curve, derive(curve, options));
  }
  const sim::Energy energy = sim.energy();
  // The energy account of docs/theory.md §16 over the run (reported, not judged: its
  // dissipation terms and the incremental bonds' strain energy are not exact over large
  // rotations). Energy created shows more plainly as more energy stored than the tools put in.
  const double balance_error =
      (energy.balance() - balance_start) / std::max(std::abs(energy.external_work()), 1e-300);
  if (stored_excess.ratio > kStoredOverWorkLimit)
    result.warnings.push_back(fmt::format(
        "the particles and bonds held {:.1f} times the energy put in (at {:.4g} mm): "
        "energy was created, so the time step {:.4g} s is too large for this specimen and "
        "fixture; try a smaller time_step",
        stored_excess.ratio, 1e3 * stored_excess.displacement, sim.time_step()));
  const sim::StabilityRecord& stability = sim.stability();
  if (stability.first_exceeded_time >= 0)
    result.warnings.push_back(fmt::format(
        "the time step {:.4g} s exceeded the stability bound of the loaded specimen, {:.4g} s "
        "(particle {}), at {:.4g} mm of travel, and reached {:.2f} times it: the run may have "
        "gained energy; leave time_step automatic, or set adaptive_time_step",
        sim.time_step(), stability.first_exceeded.bound, stability.first_exceeded.particle,
        1e3 * (lc.speed * stability.first_exceeded_time - travel0), stability.max_ratio));
  const double steps = static_cast<double>(sim.step_count());
  nlohmann::json summary = {
      {"tool", "stalkdem"},
      {"version", STALK_VERSION},
      {"status", result.status},
      {"stopped_because", result.reason},
      {"inputs", inputs_json(lc, sim)},
      {"derived", derived},
      {"particles", sim.particles().size()},
      {"bonds", sim.bonds().size()},
      {"broken_bonds", sim.n_broken_bonds()},
      {"breaks", breaks_json(lc, sim)},
      {"time_step", sim.time_step()},
      {"stability", stability_json(sim.stability())},
      {"steps", sim.step_count()},
      {"simulated_time", sim.time()},
      {"curve_rows", curve.size()},
      {"frames", frames ? frames->frames_written() : 0},
      {"wall_seconds", seconds},
      {"particle_steps_per_second",
       seconds > 0 ? static_cast<double>(sim.particles().size()) * steps / seconds : 0.0},
      {"energy_start", sim::energy_json(energy_start)},
      {"energy_end", sim::energy_json(energy)},
      {"energy_balance_error", balance_error},
      {"stored_over_work_max", stored_excess.ratio},
      {"kinetic_over_external_work",
       energy.external_work() != 0 ? energy.kinetic / std::abs(energy.external_work()) : 0.0},
      {"warnings", lc.scene.warnings}};
  if (lc.kind->laboratory_speed > 0 && steps > 0) {
    const double factor = lc.speed / lc.kind->laboratory_speed;
    summary["laboratory_rate"] = {{"speed", lc.kind->laboratory_speed},
                                  {"source", lc.kind->laboratory_source},
                                  {"speed_factor", factor},
                                  {"steps", steps * factor},
                                  {"estimated_wall_seconds", seconds * factor}};
  }
  if (control.plot && curve.size() > 1) {
    CurvePlot plot;
    plot.title = fmt::format("{} ({}): {}", lc.name, lc.kind->name, lc.specimen_name);
    plot.peak_displacement = derived["peak_displacement"].get<double>();
    plot.peak_force = derived["peak_force"].get<double>();
    plot.stem_diameter = shear ? lc.geometry.outer_diameter : 0.0;
    if (const PlotOutcome p = plot_curve(out, plot); !p.warning.empty())
      result.warnings.push_back(p.warning);
  }
  summary["run_warnings"] = result.warnings;
  io::write_atomic(out / "summary.json", summary.dump(2) + "\n");
  result.summary = std::move(summary);
  if (!diverged.empty()) throw base::NumericalError(diverged);
  return result;
}

}  // namespace stalk::loadcase
