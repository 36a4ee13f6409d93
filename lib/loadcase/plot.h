// Force–displacement plots, drawn by gnuplot from the curve.csv of a run folder.
//
// Each plot is a readable gnuplot script kept beside its output (curve.gp next to curve.csv),
// so the figure can be restyled and redrawn by hand: `gnuplot curve.gp` in the folder writes
// curve.png (pngcairo, 1000 × 650) and curve.svg. The script reads columns by their header
// names (time, displacement, force, broken, …: curve.h), so extra columns are ignored, and draws
// the displacement in mm (the csv holds m) and the force in N. It needs gnuplot 5.4 or newer
// (`set datafile columnheaders`) with the pngcairo terminal (Debian: gnuplot-nox).
//
// Running gnuplot, and what is written when it cannot run: io/gnuplot.h.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/gnuplot.h"

namespace stalk::loadcase {

using io::PlotOutcome;

/// One run: force against displacement, the peak marked, broken bonds on the right axis (when
/// curve.csv has a broken column) and, for shear, the radial strain δ/b on the top axis.
struct CurvePlot {
  std::string title;
  std::string x_label = "displacement (mm)";
  std::string y_label = "force (N)";
  double peak_displacement = 0.0;   ///< m (Derived::peak_displacement)
  double peak_force = 0.0;          ///< N (Derived::peak_force)
  double stem_diameter = 0.0;       ///< b (m); > 0 adds the top axis ε = δ/b (shear)
  std::string gnuplot = "gnuplot";  ///< the program, looked up on PATH
};

/// Writes folder/curve.gp and draws folder/curve.png and folder/curve.svg from folder/curve.csv.
/// Throws std::runtime_error when curve.csv cannot be read or lacks a displacement or force
/// column, or when the script cannot be written.
PlotOutcome plot_curve(const std::filesystem::path& folder, const CurvePlot& plot);

struct RateSeries {
  std::filesystem::path csv;  ///< a curve.csv, absolute or relative to the plot's folder
  std::string label;          ///< legend entry, e.g. "25 mm/min"
};

/// Several runs overlaid with a legend (a loading-rate study).
struct RatePlot {
  std::string name = "rate";  ///< file stem: <name>.gp, <name>.png, <name>.svg
  std::string title;
  std::string x_label = "displacement (mm)";
  std::string y_label = "force (N)";
  std::vector<RateSeries> series;
  std::string gnuplot = "gnuplot";
};

/// Writes folder/<name>.gp and draws folder/<name>.png and .svg. Throws std::invalid_argument
/// for no series or a name other than letters, digits, '_', '-' and inner '.', and
/// std::runtime_error when a series' csv cannot be read or lacks a displacement or force column.
PlotOutcome plot_rate_study(const std::filesystem::path& folder, const RatePlot& plot);

}  // namespace stalk::loadcase
