// The figures of a calibration report, each a gnuplot script beside its CSV data (io/gnuplot.h:
// redrawn by hand with `gnuplot NAME.gp`, atomic outputs, a warning instead of a failure when
// gnuplot is missing).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/gnuplot.h"

namespace stalk::calibrate {

/// Bars of |t| per term, largest first, coloured by the sign of t, with the t_critical line.
struct ParetoChart {
  std::string name, title;
  std::vector<std::string> terms;
  std::vector<double> t;
  double t_critical = 0.0;
  std::string line_label;           ///< "t(0.975, 3.7) = 3.06"
  std::string gnuplot = "gnuplot";  ///< the program, looked up on PATH
};
io::PlotOutcome draw_pareto(const std::filesystem::path& folder, const ParetoChart& c);

/// A response over two factors as a colour map, the design points and the optimum on it.
struct SurfaceChart {
  std::string name, title, x_label, y_label, z_label;
  std::vector<double> x, y;              ///< grid axes (actual units)
  std::vector<std::vector<double>> z;    ///< z[i][j] at x[i], y[j]
  std::vector<double> point_x, point_y;  ///< design points
  double optimum_x = 0.0, optimum_y = 0.0;
  std::string gnuplot = "gnuplot";  ///< the program, looked up on PATH
};
io::PlotOutcome draw_surface(const std::filesystem::path& folder, const SurfaceChart& c);

/// Predicted against simulated, with the line y = x; the confirmation marked apart.
struct ParityChart {
  std::string name, title, unit;
  std::vector<double> simulated, predicted;
  double confirm_simulated = 0.0, confirm_predicted = 0.0;
  std::string gnuplot = "gnuplot";  ///< the program, looked up on PATH
};
io::PlotOutcome draw_parity(const std::filesystem::path& folder, const ParityChart& c);

/// Force against displacement of simulated runs and of measured replicates (curve.csv-style
/// CSVs in SI), with horizontal target lines.
struct CurveChart {
  std::string name, title;
  std::vector<std::filesystem::path> simulated;  ///< relative to the folder
  std::vector<std::string> simulated_labels;
  std::vector<std::filesystem::path> measured;  ///< relative to the folder
  std::vector<double> target_forces;            ///< N, drawn as lines
  std::vector<std::string> target_labels;
  std::string gnuplot = "gnuplot";  ///< the program, looked up on PATH
};
io::PlotOutcome draw_curves(const std::filesystem::path& folder, const CurveChart& c);

}  // namespace stalk::calibrate
