// The registry of load cases: one entry per laboratory test, each with its fixtures, its
// default input (embedded loadcases/*.yaml) and its derived results. The driver (driver.h)
// runs every entry the same way.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "loadcase/curve.h"
#include "loadcase/derived.h"
#include "loadcase/load_case.h"

namespace stalk::loadcase {

struct TestKind {
  std::string name;                   ///< the command and the `test:` key
  std::string summary;                ///< one line
  std::vector<std::string> fixtures;  ///< fixture types, the first the default
  std::string default_file;           ///< embedded default load case
  bool radial_strain = false;         ///< curve.csv and the plot also give δ/b (shear)
  double laboratory_speed = 0.0;      ///< m/s of the laboratory test (0: not published)
  std::string laboratory_source;      ///< where that speed comes from
  /// Adds tools or grips to lc.scene and sets lc.loading; lc.geometry is measured already.
  void (*place)(LoadCase& lc) = nullptr;
  /// The test's own derived results (moduli, strengths) from the curve and the common ones.
  nlohmann::json (*derive)(const LoadCase& lc, const Curve& curve, const Derived& common) = nullptr;
  /// The fixture's own dimensions as resolved (for summary.json).
  nlohmann::json (*fixture_json)(const Fixture& fixture) = nullptr;
};

const std::vector<TestKind>& registry();

/// The entry named `name`, or nullptr.
const TestKind* find_test(const std::string& name);

}  // namespace stalk::loadcase
