#include "loadcase/plot.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "io/gnuplot.h"

namespace stalk::loadcase {
namespace {

namespace fs = std::filesystem;

using io::gp_data_file;
using io::gp_string;

std::string number(double v) {
  return fmt::format("{:.9g}", v);
}

std::vector<std::string> csv_columns(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header;
  if (!in || !std::getline(in, header))
    throw std::runtime_error("cannot read the header row of " + csv.string());
  std::vector<std::string> columns;
  std::size_t start = 0;
  while (start <= header.size()) {
    const std::size_t end = std::min(header.find(',', start), header.size());
    std::string name = header.substr(start, end - start);
    const auto blank = [](char ch) { return ch == ' ' || ch == '\t' || ch == '\r'; };
    while (!name.empty() && blank(name.back()))
      name.pop_back();
    name.erase(0, std::min(name.size(), name.find_first_not_of(" \t")));
    columns.push_back(name);
    start = end + 1;
  }
  for (const char* required : {"displacement", "force"})
    if (std::find(columns.begin(), columns.end(), required) == columns.end())
      throw std::runtime_error(
          fmt::format("{} has no '{}' column in its header row", csv.string(), required));
  return columns;
}

// The force against the displacement (in mm) of one csv, as a plot element.
std::string force_line(const fs::path& csv, std::string_view title) {
  return fmt::format(
      "{} using (column(\"displacement\")*mm):(column(\"force\")) with lines linewidth 2 title {}",
      gp_data_file(csv), gp_string(title));
}

std::string script_head(const std::string& name, std::string_view what) {
  return fmt::format(
      "# {0}.gp: {1}, written by stalkdem.\n"
      "# Draw it again in this folder with `gnuplot {0}.gp` (gnuplot 5.4 or newer): it writes\n"
      "# {0}.png and {0}.svg. The csv holds SI units (m, N); displacements are drawn in mm.\n"
      "\n"
      "# stalkdem sets tmp_suffix, and renames the files once they are complete.\n"
      "if (!exists(\"tmp_suffix\")) tmp_suffix = \"\"\n"
      "set datafile separator comma\n"
      "set datafile columnheaders\n"
      "mm = 1e3  # m -> mm\n"
      "\n",
      name, what);
}

std::string axes(std::string_view title, std::string_view x_label, std::string_view y_label) {
  return fmt::format(
      "set title {}\n"
      "set xlabel {}\n"
      "set ylabel {}\n"
      "set grid\n"
      "set key top left box opaque width 2\n"
      "set offsets graph 0, graph 0, graph 0.08, graph 0  # room for the peak label\n",
      gp_string(title), gp_string(x_label), gp_string(y_label));
}

std::string script_outputs(const std::string& name, const std::vector<std::string>& elements) {
  std::string plot = "plot ";
  for (std::size_t k = 0; k < elements.size(); ++k)
    plot += (k ? ", \\\n     " : "") + elements[k];
  return io::gp_outputs(name, plot);
}

}  // namespace

PlotOutcome plot_curve(const fs::path& folder, const CurvePlot& plot) {
  const std::vector<std::string> columns = csv_columns(folder / "curve.csv");
  const bool has_broken = std::find(columns.begin(), columns.end(), "broken") != columns.end();
  std::string s = script_head("curve", "force against displacement of curve.csv");
  s += axes(plot.title, plot.x_label, plot.y_label);
  const double peak_mm = plot.peak_displacement * 1e3;
  std::string peak_text = fmt::format("peak {:.4g} N at {:.4g} mm", plot.peak_force, peak_mm);
  if (plot.stem_diameter > 0.0) {
    peak_text += fmt::format(", strain {:.4g}", plot.peak_displacement / plot.stem_diameter);
    s += fmt::format(
        "\n"
        "b = {}  # stem diameter (m): the top axis is the radial strain δ/b\n"
        "set link x2 via x/(mm*b) inverse x*(mm*b)\n"
        "set x2label 'radial strain Δb/b'\n"
        "set x2tics\n"
        "set xtics nomirror\n",
        number(plot.stem_diameter));
  }
  s += fmt::format(
      "\n"
      "set label 1 {} at {}, {} point pointtype 7 pointsize 1.5 offset 1, 0.8\n",
      gp_string(peak_text), number(peak_mm), number(plot.peak_force));
  std::vector<std::string> elements = {force_line("curve.csv", "force")};
  if (has_broken) {
    s += "set ytics nomirror\n"
         "set y2tics\n"
         "set y2label 'broken bonds'\n"
         "set y2range [0:*]\n";
    elements.push_back(
        "'' using (column(\"displacement\")*mm):(column(\"broken\")) axes x1y2 with steps "
        "linecolor rgb '#888888' title 'broken bonds'");
  }
  return io::gnuplot_draw(folder, "curve", s + script_outputs("curve", elements), plot.gnuplot);
}

PlotOutcome plot_rate_study(const fs::path& folder, const RatePlot& plot) {
  if (!io::is_plain_name(plot.name))
    throw std::invalid_argument(
        fmt::format("plot name '{}' must be letters, digits, '_', '-' and inner '.'", plot.name));
  if (plot.series.empty()) throw std::invalid_argument("a rate-study plot needs a series");
  std::string s = script_head(plot.name, "force against displacement of several runs");
  s += axes(plot.title, plot.x_label, plot.y_label);
  std::vector<std::string> elements;
  for (const auto& series : plot.series) {
    if (series.csv.empty()) throw std::invalid_argument("a rate-study series has no csv file");
    csv_columns(series.csv.is_absolute() ? series.csv : folder / series.csv);  // throws if wrong
    elements.push_back(force_line(series.csv, series.label));
  }
  return io::gnuplot_draw(folder, plot.name, s + script_outputs(plot.name, elements), plot.gnuplot);
}

}  // namespace stalk::loadcase
