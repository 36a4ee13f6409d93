#include "diagnose/charts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "calibrate/targets.h"
#include "diagnose/features.h"
#include "io/atomic_file.h"

namespace stalk::diagnose {
namespace {

using io::gp_data_file;
using io::gp_string;

std::string num(double v) {
  return std::isfinite(v) ? fmt::format("{:.10g}", v) : "NaN";
}

std::string head(const std::string& name, const std::string& what) {
  return fmt::format(
      "# {0}.gp: {1}, written by stalkdem.\n"
      "# Draw it again in this folder with `gnuplot {0}.gp` (gnuplot 5.4 or newer).\n"
      "if (!exists(\"tmp_suffix\")) tmp_suffix = \"\"\n"
      "set datafile separator comma\n"
      "set datafile columnheaders\n"
      "set datafile missing 'NaN'\n",
      name, what);
}

}  // namespace

io::PlotOutcome draw_heatmap(const std::filesystem::path& folder, const std::string& name,
                             const HeatMap& h, const std::string& gnuplot) {
  std::string csv = "column,row,z,clipped,label\n";
  for (std::size_t r = 0; r < h.rows.size(); ++r)
    for (std::size_t c = 0; c < h.columns.size(); ++c) {
      const double z = h.z[r][c];
      csv += fmt::format("{},{},{},{},{}\n", c, r, num(z),
                         num(std::isfinite(z) ? std::clamp(z, -5.0, 5.0) : z),
                         std::isfinite(z) ? fmt::format("{:.1f}", z) : "-");
    }
  io::write_atomic(folder / (name + ".csv"), csv);
  std::string xt, yt;
  for (std::size_t c = 0; c < h.columns.size(); ++c)
    xt += fmt::format("{}{} {}", c ? ", " : "", gp_string(h.columns[c]), c);
  for (std::size_t r = 0; r < h.rows.size(); ++r)
    yt += fmt::format("{}{} {}", r ? ", " : "", gp_string(h.rows[r]), r);
  std::string s = head(name, "z of the gap, load case by quantity");
  s += fmt::format(
      "set title {}\n"
      "set xtics ({}) rotate by -35 nomirror\n"
      "set ytics ({}) nomirror\n"
      "set xrange [-0.5:{}]\nset yrange [-0.5:{}]\n"
      "set cbrange [-5:5]\nset cblabel 'z = (simulated - measured)/SE (clipped at 5)'\n"
      "set palette defined (-5 '#2166ac', 0 '#f7f7f7', 5 '#b2182b')\n"
      "set bmargin 8\nunset key\n",
      gp_string(h.title), xt, yt, num(h.columns.size() - 0.5), num(h.rows.size() - 0.5));
  const std::string plot = fmt::format(
      "plot {0} using 1:2:4 with image, \\\n"
      "     {0} using 1:2:5 with labels font ',10'",
      gp_data_file(name + ".csv"));
  return io::gnuplot_draw(folder, name, s + io::gp_outputs(name, plot, 1000, 500), gnuplot);
}

io::PlotOutcome draw_overlay(const std::filesystem::path& folder, const std::string& name,
                             const CurveOverlay& c, const std::string& gnuplot) {
  // The band at 61 stations from 0 to the shortest replicate's end.
  double end = std::numeric_limits<double>::infinity();
  for (const auto& d : c.replicate_d)
    end = std::min(end, d.back());
  std::string band = "displacement_mm,mean,low,high,min,max\n";
  if (!c.replicate_d.empty())
    for (int s = 0; s <= 60; ++s) {
      const double x = end * s / 60;
      std::vector<double> f;
      for (std::size_t r = 0; r < c.replicate_d.size(); ++r)
        f.push_back(calibrate::interpolate(c.replicate_d[r], c.replicate_f[r], x));
      const Stats st = stats(f);
      const double sd = std::isfinite(st.sd) ? st.sd : 0.0;
      double lo = std::numeric_limits<double>::quiet_NaN(), hi = lo;
      for (const double v : f)  // a replicate that starts later has no force here
        if (std::isfinite(v))
          lo = std::isfinite(lo) ? std::min(lo, v) : v,
          hi = std::isfinite(hi) ? std::max(hi, v) : v;
      band += fmt::format("{},{},{},{},{},{}\n", num(1e3 * x), num(st.mean), num(st.mean - sd),
                          num(st.mean + sd), num(lo), num(hi));
    }
  io::write_atomic(folder / (name + ".csv"), band);
  std::string plot = fmt::format(
      "plot {0} using 1:5:6 with filledcurves fillcolor rgb '#dddddd' title 'replicates: min-max', "
      "\\\n     {0} using 1:3:4 with filledcurves fillcolor rgb '#9ecae1' title 'mean ± SD', "
      "\\\n     {0} using 1:2 with lines linewidth 2 linecolor rgb '#08519c' title 'measured mean'",
      gp_data_file(name + ".csv"));
  const char* colours[] = {"#d7301f", "#238b45", "#6a51a3", "#ff7f00"};
  for (std::size_t m = 0; m < c.model_d.size(); ++m) {
    std::string csv = "displacement_mm,force\n";
    for (std::size_t k = 0; k < c.model_d[m].size(); ++k)
      csv += fmt::format("{},{}\n", num(1e3 * c.model_d[m][k]), num(c.model_f[m][k]));
    const std::string file = fmt::format("{}_model{}.csv", name, m);
    io::write_atomic(folder / file, csv);
    plot += fmt::format(
        ", \\\n     {} using 1:2 with lines linewidth 2 dashtype {} linecolor rgb "
        "'{}' title {}",
        gp_data_file(file), m == 0 ? 1 : 2, colours[m % 4], gp_string(c.model_labels[m]));
  }
  std::string s = head(name, "measured replicates against the model");
  s += fmt::format(
      "set title {}\nset xlabel 'displacement (mm)'\nset ylabel 'force (N)'\n"
      "set grid\nset key top left box opaque\n",
      gp_string(c.title));
  return io::gnuplot_draw(folder, name, s + io::gp_outputs(name, plot, 1000, 650), gnuplot);
}

}  // namespace stalk::diagnose
