// The diagnosis' report: report.md (the three stages, their tables and figures), diagnosis.json
// (the same for scripts) and figures/ (heat map, curve overlays).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnose/diagnosis.h"
#include "diagnose/runner.h"

namespace stalk::diagnose {

nlohmann::json to_json(const Diagnosis& d, const DiagnosisResult& res);

/// Writes report.md, diagnosis.json and figures/ into `out`; returns a warning per figure that
/// could not be drawn.
std::vector<std::string> write_report(const Diagnosis& d, const DiagnosisResult& res,
                                      const std::filesystem::path& out,
                                      const std::string& gnuplot = "gnuplot");

/// The linear attribution's verdict and the effect it names, in one line.
std::string attribution_line(const Diagnosis& d, const DiagnosisResult& res);
/// That line and what the held-out load cases say, for the terminal and the report.
std::string verdict_line(const Diagnosis& d, const DiagnosisResult& res);

}  // namespace stalk::diagnose
