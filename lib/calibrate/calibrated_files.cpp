#include "calibrate/report.h"

#include <cctype>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "config/reader.h"
#include "io/atomic_file.h"
#include "loadcase/load_case.h"
#include "scene/scene.h"

namespace stalk::calibrate {

namespace fs = std::filesystem;

std::string file_stem(const std::string& name) {
  std::string s = fs::path(name).stem().string();
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
  return s.empty() ? "case" : s;
}

std::vector<std::string> calibrated_assignments(const Calibration& cal,
                                                const CalibrationResult& res) {
  std::vector<std::string> out;
  for (std::size_t j = 0; j < cal.factors.size(); ++j)
    out.push_back(cal.factors[j].factor.range.name + "=" +
                  study::quantity_text(res.parameters[j], cal.factors[j].factor.unit));
  return out;
}

void write_calibrated_files(const Calibration& cal, const CalibrationResult& res,
                            const material::Library& library, const fs::path& out) {
  const fs::path dir = out / "calibrated";
  fs::create_directories(dir);
  const std::vector<std::string> assignments = calibrated_assignments(cal, res);
  YAML::Emitter params;
  params << YAML::Comment(
      fmt::format("stalk calibrate {}: the calibrated values, as --set assignments", cal.name));
  params << YAML::BeginMap << YAML::Key << "set" << YAML::Value << YAML::BeginSeq;
  for (const auto& a : assignments)
    params << YAML::DoubleQuoted << a;
  params << YAML::EndSeq << YAML::EndMap;
  io::write_atomic(dir / "parameters.yaml", std::string(params.c_str()) + "\n");
  std::vector<std::string> interactions;
  for (std::size_t c = 0; c < cal.load_cases.size(); ++c) {
    const auto& lt = cal.load_cases[c];
    std::vector<std::string> all = lt.set;
    all.insert(all.end(), assignments.begin(), assignments.end());
    std::vector<std::string> own;
    loadcase::InputOverrides others;
    loadcase::split_overrides(all, own, others);
    study::Study s;
    s.folder = cal.folder, s.name = cal.name;
    config::Document doc = study::load_case_file(s, lt.name);
    for (const auto& o : own)
      doc.apply_override(o);
    const config::Reader r(doc, loadcase::load_case_schema());
    config::Document specimen = scene::load_specimen(r, doc);
    for (const auto& o : others.specimen)
      specimen.apply_override(o);
    const std::string stem = file_stem(lt.name);
    YAML::Emitter se;
    se << YAML::Comment(
        fmt::format("The specimen of {} with the values of stalk calibrate {} (from {})", lt.name,
                    cal.name, specimen.name()));
    se << specimen.root();
    io::write_atomic(dir / (stem + "_specimen.yaml"), std::string(se.c_str()) + "\n");
    YAML::Node root = YAML::Clone(doc.root());
    root["specimen"] = stem + "_specimen.yaml";
    root["name"] = stem + "_calibrated";
    YAML::Emitter le;
    le << YAML::Comment(fmt::format("{} with the values of stalk calibrate {} (from {})", lt.name,
                                    cal.name, doc.name()));
    le << root;
    io::write_atomic(dir / (stem + ".yaml"), std::string(le.c_str()) + "\n");
    if (!others.interactions.empty()) interactions = others.interactions;
  }
  if (!interactions.empty()) {
    const auto doc = library.interactions_file(cal.folder, interactions);
    YAML::Emitter ie;
    ie << YAML::Comment(
        fmt::format("Interaction pairs with the values of stalk calibrate {}", cal.name));
    ie << doc->root();
    io::write_atomic(dir / "interactions.yaml", std::string(ie.c_str()) + "\n");
  }
}

}  // namespace stalk::calibrate
