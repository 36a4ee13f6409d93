#include "calibrate/charts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "io/atomic_file.h"

namespace stalk::calibrate {
namespace {

namespace fs = std::filesystem;
using io::gp_data_file;
using io::gp_string;

std::string head(const std::string& name, const std::string& what) {
  if (!io::is_plain_name(name))
    throw std::invalid_argument("figure name '" + name + "' is not a plain file name");
  return fmt::format(
      "# {0}.gp: {1}, written by stalkdem.\n"
      "# Draw it again in this folder with `gnuplot {0}.gp` (gnuplot 5.4 or newer): it writes\n"
      "# {0}.png and {0}.svg from {0}.csv.\n"
      "\n"
      "# stalkdem sets tmp_suffix, and renames the files once they are complete.\n"
      "if (!exists(\"tmp_suffix\")) tmp_suffix = \"\"\n"
      "set datafile separator comma\n"
      "set datafile columnheaders\n",
      name, what);
}

std::string num(double v) {
  return fmt::format("{:.10g}", v);
}

std::string titles(const std::string& title, const std::string& x, const std::string& y) {
  return fmt::format("set title {}\nset xlabel {}\nset ylabel {}\nset grid\n", gp_string(title),
                     gp_string(x), gp_string(y));
}

}  // namespace

io::PlotOutcome draw_pareto(const fs::path& folder, const ParetoChart& c) {
  std::string csv = "term,t,abs_t\n";
  for (std::size_t k = 0; k < c.terms.size(); ++k) {
    std::string term = c.terms[k];
    std::replace(term.begin(), term.end(), ',', ' ');
    csv += fmt::format("{},{},{}\n", term, num(c.t[k]), num(std::abs(c.t[k])));
  }
  io::write_atomic(folder / (c.name + ".csv"), csv);
  std::string s = head(c.name, "Pareto chart of standardised effects");
  s += titles(c.title, "term", "standardised effect |t|");
  s += fmt::format(
      "set style fill solid 0.7 border -1\n"
      "set boxwidth 0.7\n"
      "set xrange [-0.6:{}]\n"
      "set yrange [0:*]\n"
      "set xtics rotate by -40 nomirror\n"
      "set key top right box opaque\n"
      "tcrit = {}\n",
      num(static_cast<double>(c.terms.size()) - 0.4), num(c.t_critical));
  const std::string plot = fmt::format(
      "plot {0} using 0:(column(\"abs_t\")):(column(\"t\") > 0 ? 0x3366cc : 0xcc3333):"
      "xtic(strcol(\"term\")) with boxes linecolor rgb variable title 'effect (blue +, red -)', "
      "\\\n     tcrit with lines dashtype 2 linewidth 2 linecolor rgb 'black' title {1}",
      gp_data_file(c.name + ".csv"), gp_string(c.line_label));
  return io::gnuplot_draw(folder, c.name, s + io::gp_outputs(c.name, plot, 900, 600), c.gnuplot);
}

io::PlotOutcome draw_surface(const fs::path& folder, const SurfaceChart& c) {
  std::string csv = "x,y,z\n";
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    for (std::size_t j = 0; j < c.y.size(); ++j)
      csv += fmt::format("{},{},{}\n", num(c.x[i]), num(c.y[j]), num(c.z[i][j]));
    csv += "\n";
  }
  io::write_atomic(folder / (c.name + ".csv"), csv);
  std::string points = "x,y\n";
  for (std::size_t k = 0; k < c.point_x.size(); ++k)
    points += fmt::format("{},{}\n", num(c.point_x[k]), num(c.point_y[k]));
  io::write_atomic(folder / (c.name + "_points.csv"), points);
  std::string s = head(c.name, "a fitted response surface over two factors");
  s += titles(c.title, c.x_label, c.y_label);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& row : c.z)
    for (const double v : row)
      lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi > lo)) hi = lo + 1.0;
  // The colour range is the surface's (the design points, drawn at z = 0, would widen it).
  s += fmt::format(
      "set cbrange [{}:{}]\n"
      "set ylabel rotate parallel\n"
      "set lmargin at screen 0.16\n"
      "set format x '%.4g'\n"
      "set format y '%.4g'\n",
      num(lo), num(hi));
  s += fmt::format(
      "set pm3d map\n"
      "set autoscale fix\n"
      "set palette rgbformulae 33,13,10\n"
      "set cblabel {}\n"
      "unset key  # the title says what the dots are\n"
      "set label 1 'optimum' at {},{},0 point pointtype 3 pointsize 2 linecolor rgb 'white' "
      "offset 1,1 front textcolor rgb 'white'\n",
      gp_string(c.z_label), num(c.optimum_x), num(c.optimum_y));
  const std::string plot = fmt::format(
      "splot {0} using 1:2:3 with pm3d notitle, \\\n"
      "      {1} using 1:2:(0) with points pointtype 7 pointsize 1.2 linecolor rgb 'black' "
      "notitle",
      gp_data_file(c.name + ".csv"), gp_data_file(c.name + "_points.csv"));
  return io::gnuplot_draw(folder, c.name, s + io::gp_outputs(c.name, plot, 900, 700), c.gnuplot);
}

io::PlotOutcome draw_parity(const fs::path& folder, const ParityChart& c) {
  std::string csv = "simulated,predicted\n";
  double lo = c.confirm_simulated, hi = c.confirm_simulated;
  for (std::size_t k = 0; k < c.simulated.size(); ++k) {
    csv += fmt::format("{},{}\n", num(c.simulated[k]), num(c.predicted[k]));
    lo = std::min({lo, c.simulated[k], c.predicted[k]});
    hi = std::max({hi, c.simulated[k], c.predicted[k]});
  }
  io::write_atomic(folder / (c.name + ".csv"), csv);
  const double pad = 0.05 * (hi - lo + std::abs(hi) * 1e-6);
  std::string s = head(c.name, "predicted against simulated");
  s += titles(c.title, "simulated (" + c.unit + ")", "predicted by the model (" + c.unit + ")");
  s += fmt::format(
      "set xrange [{0}:{1}]\nset yrange [{0}:{1}]\nset size ratio -1\n"
      "set key top left box opaque\n",
      num(lo - pad), num(hi + pad));
  const std::string plot = fmt::format(
      "plot x with lines dashtype 2 linecolor rgb 'gray40' title 'y = x', \\\n"
      "     {0} using (column(\"simulated\")):(column(\"predicted\")) with points pointtype 7 "
      "pointsize 1.3 linecolor rgb '#3366cc' title 'design points', \\\n"
      "     '+' using ({1}):({2}) every ::0::0 with points pointtype 5 pointsize 1.8 "
      "linecolor rgb '#cc3333' title 'confirmation'",
      gp_data_file(c.name + ".csv"), num(c.confirm_simulated), num(c.confirm_predicted));
  return io::gnuplot_draw(folder, c.name, s + io::gp_outputs(c.name, plot, 750, 700), c.gnuplot);
}

io::PlotOutcome draw_curves(const fs::path& folder, const CurveChart& c) {
  std::string s = head(c.name, "simulated and measured force against displacement");
  s += titles(c.title, "displacement (mm)", "force (N)");
  s += "set key top left box opaque\nmm = 1e3\n";
  std::vector<std::string> elements;
  for (std::size_t k = 0; k < c.measured.size(); ++k)
    elements.push_back(fmt::format(
        "{} using (column(\"displacement\")*mm):(column(\"force\")) with lines linewidth 1.5 "
        "linecolor rgb 'gray60' title {}",
        gp_data_file(c.measured[k]), gp_string(k == 0 ? "measured replicates" : "")));
  for (std::size_t k = 0; k < c.simulated.size(); ++k)
    elements.push_back(fmt::format(
        "{} using (column(\"displacement\")*mm):(column(\"force\")) with lines linewidth 2.5 "
        "title {}",
        gp_data_file(c.simulated[k]), gp_string(c.simulated_labels[k])));
  for (std::size_t k = 0; k < c.target_forces.size(); ++k)
    elements.push_back(fmt::format("{} with lines dashtype 2 linewidth 2 title {}",
                                   num(c.target_forces[k]), gp_string(c.target_labels[k])));
  std::string plot = "plot ";
  for (std::size_t k = 0; k < elements.size(); ++k)
    plot += (k ? ", \\\n     " : "") + elements[k];
  return io::gnuplot_draw(folder, c.name, s + io::gp_outputs(c.name, plot), c.gnuplot);
}

}  // namespace stalk::calibrate
