// The diagnosis' figures (gnuplot scripts beside their CSV data, io/gnuplot.h):
//   gap_heatmap     z of every load case × quantity of the base model (colour clipped at ±5)
//   curves_<case>   the measured replicates' band (mean ± SD, and min–max) with the base model's
//                   curve and those of the confirmed models
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/gnuplot.h"

namespace stalk::diagnose {

struct HeatMap {
  std::vector<std::string> rows, columns;  ///< load cases, quantities
  std::vector<std::vector<double>> z;      ///< rows × columns (NaN: not compared)
  std::string title;
};

io::PlotOutcome draw_heatmap(const std::filesystem::path& folder, const std::string& name,
                             const HeatMap& h, const std::string& gnuplot);

struct CurveOverlay {
  std::string title;
  std::vector<std::vector<double>> replicate_d, replicate_f;  ///< SI
  std::vector<std::string> model_labels;
  std::vector<std::vector<double>> model_d, model_f;  ///< SI
};

io::PlotOutcome draw_overlay(const std::filesystem::path& folder, const std::string& name,
                             const CurveOverlay& c, const std::string& gnuplot);

}  // namespace stalk::diagnose
