// The gnuplot scripts and their drawings; the drawings are checked where gnuplot is on PATH.
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>

#include "loadcase/plot.h"
#include "support.h"

using namespace stalk;
namespace fs = std::filesystem;

namespace {

using stalk::test::file_text;

bool has_gnuplot() {
  return std::system("command -v gnuplot > /dev/null 2>&1") == 0;
}

// A shear-like curve: a rise to `peak` N at 2 mm, bonds breaking, a fall to a third.
void write_curve_csv(const fs::path& file, double peak) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file);
  out << "time,displacement,force,fx,fy,fz,broken,kinetic,bond_strain,external_work\n";
  for (int k = 0; k <= 30; ++k) {
    const double x = 1e-4 * k;
    const double f = k <= 20 ? 0.2 + (peak - 0.2) * k / 20.0 : peak / 3;
    const int broken = k < 18 ? 0 : 40 * (k - 17);
    out << 0.01 * k << ',' << x << ',' << f << ",0,0," << -f << ',' << broken << ",1e-6,1e-3,"
        << 0.5 * f * x << '\n';
  }
}

// No temporary file of an atomic write is left behind.
bool has_temporaries(const fs::path& folder) {
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
  return false;
}

void check_drawn(const loadcase::PlotOutcome& out, const fs::path& folder,
                 const std::string& name) {
  INFO(out.warning);
  REQUIRE(out.is_drawn);
  CHECK(out.warning.empty());
  const std::string png = file_text(folder / (name + ".png"));
  CHECK(png.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  const std::string svg = file_text(folder / (name + ".svg"));
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK_FALSE(has_temporaries(folder));
}

}  // namespace

TEST_CASE("the curve plot: a script beside the data, drawn in a folder with odd characters",
          "[plot]") {
  const fs::path folder = test::fresh_folder("plot it's a \"dir\" $(x)");
  write_curve_csv(folder / "curve.csv", 220.0);
  loadcase::CurvePlot plot;
  // Text that would end a double-quoted string and run a command, were it not quoted.
  plot.title = "it's \"shear\"'; system('touch injected') #\nsecond line";
  plot.peak_displacement = 2e-3;
  plot.peak_force = 220.0;
  plot.stem_diameter = 8e-3;
  const auto out = loadcase::plot_curve(folder, plot);
  CHECK(out.script == folder / "curve.gp");
  const std::string gp = file_text(out.script);
  CHECK(gp.find("set title 'it''s \"shear\"''; system(''touch injected'') # second line'") !=
        std::string::npos);
  CHECK(gp.find("set output 'curve.png'.tmp_suffix") != std::string::npos);
  CHECK(gp.find("set link x2 via x/(mm*b) inverse x*(mm*b)") != std::string::npos);
  CHECK(gp.find("axes x1y2") != std::string::npos);
  CHECK(gp.find("peak 220 N at 2 mm, strain 0.25") != std::string::npos);
  CHECK(gp.find(folder.filename().string()) == std::string::npos);
  if (has_gnuplot()) {
    check_drawn(out, folder, "curve");
    CHECK_FALSE(fs::exists(folder / "injected"));
  }
}

TEST_CASE("without gnuplot the script stays and a warning says so", "[plot]") {
  const fs::path folder = test::fresh_folder("plot-missing");
  write_curve_csv(folder / "curve.csv", 10.0);
  loadcase::CurvePlot plot;
  plot.gnuplot = "stalk-no-such-gnuplot";
  const auto out = loadcase::plot_curve(folder, plot);
  CHECK_FALSE(out.is_drawn);
  CHECK_THAT(out.warning, Catch::StartsWith("cannot run stalk-no-such-gnuplot: No such file") &&
                              Catch::Contains("curve.gp kept"));
  CHECK(fs::exists(folder / "curve.gp"));
  CHECK_FALSE(fs::exists(folder / "curve.png"));
  CHECK_FALSE(has_temporaries(folder));
}

TEST_CASE("a failing gnuplot leaves no drawing, half or whole", "[plot]") {
  const fs::path folder = test::fresh_folder("plot-failing");
  std::ofstream(folder / "curve.csv") << "time,displacement,force\n";  // no rows to draw
  const auto out = loadcase::plot_curve(folder, {});
  CHECK(fs::exists(out.script));
  if (has_gnuplot()) {
    CHECK_FALSE(out.is_drawn);
    CHECK_THAT(out.warning, Catch::StartsWith("gnuplot exited with status"));
    CHECK_FALSE(fs::exists(folder / "curve.png"));
    CHECK_FALSE(fs::exists(folder / "curve.svg"));
    CHECK_FALSE(has_temporaries(folder));
  }
  // Without a broken column there is no right axis.
  CHECK(file_text(out.script).find("y2") == std::string::npos);
}

TEST_CASE("a curve.csv that is missing or lacks the force column is an error", "[plot]") {
  const fs::path folder = test::fresh_folder("plot-bad-csv");
  CHECK_THROWS_WITH(loadcase::plot_curve(folder, {}),
                    Catch::StartsWith("cannot read the header row of"));
  std::ofstream(folder / "curve.csv") << "time,displacement,fz\n0,0,1\n";
  CHECK_THROWS_WITH(loadcase::plot_curve(folder, {}), Catch::EndsWith("has no 'force' column in "
                                                                      "its header row"));
}

TEST_CASE("the rate-study plot overlays several curves with a legend", "[plot]") {
  const fs::path folder = test::fresh_folder("plot-rate");
  loadcase::RatePlot plot;
  plot.title = "loading rate";
  // A leading '<' would make gnuplot read a command's output; the script names it ./<…
  const std::vector<std::string> dirs = {"rate_v", "rate_v2", "<rate_v4"};
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    write_curve_csv(folder / dirs[k] / "curve.csv", 100.0 + 20.0 * k);
    plot.series.push_back({fs::path(dirs[k]) / "curve.csv", fmt::format("{} mm/min", 25 << k)});
  }
  const auto out = loadcase::plot_rate_study(folder, plot);
  CHECK(out.script == folder / "rate.gp");
  const std::string gp = file_text(out.script);
  CHECK(gp.find("'./rate_v2/curve.csv' using") != std::string::npos);
  CHECK(gp.find("'./<rate_v4/curve.csv' using") != std::string::npos);
  CHECK(gp.find("title '100 mm/min'") != std::string::npos);
  CHECK(gp.find("set output 'rate.svg'.tmp_suffix") != std::string::npos);
  if (has_gnuplot()) check_drawn(out, folder, "rate");

  auto bad = plot;
  bad.name = "../rate";
  CHECK_THROWS_AS(loadcase::plot_rate_study(folder, bad), std::invalid_argument);
  bad = plot;
  bad.series.clear();
  CHECK_THROWS_WITH(loadcase::plot_rate_study(folder, bad), "a rate-study plot needs a series");
  bad = plot;
  bad.series.push_back({"rate_v8/curve.csv", "200 mm/min"});
  CHECK_THROWS_WITH(loadcase::plot_rate_study(folder, bad), Catch::Contains("rate_v8/curve.csv"));
}
