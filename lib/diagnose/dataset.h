// A measured dataset for the gap diagnosis (`stalk diagnose`): one folder, one subfolder per
// load case. Each subfolder holds the replicates' force–displacement curves (CSV, a header row
// with `displacement` and `force` columns) and `metadata.yaml`:
//
//   test: shear                        # the test kind; the diagnosis checks its load case's
//   displacement_unit: mm
//   force_unit: N
//   specimens:                          # one per replicate curve
//     - {id: S01, curve: S01.csv, diameter: 10.2 mm, wall: 3.1 mm, section: internode,
//        moisture: 0.84, speed: 25 mm/min}
//   summaries:                          # published values where curves are missing
//     - {feature: peak_force, mean: 220.57 N, n: 10, source: gao2024}
//     - {feature: shear.strength, range: [2.24 MPa, 4.38 MPa], source: agres_stem}
//
// Every CSV in the folder must be a specimen's curve, and every specimen's curve must be there:
// the diagnosis never drops a replicate. A folder with neither specimens nor summaries is an
// error. A `range` stands for mean = (lo + hi)/2 and SD = (hi − lo)/d₂(n), d₂ the expected range
// of n standard normal samples (Tippett 1925); without n, SD = (hi − lo)/4 (Hozo et al. 2005).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "diagnose/features.h"

namespace stalk::diagnose {

struct SpecimenRecord {
  std::string id;
  std::filesystem::path curve;
  std::optional<double> diameter, wall, moisture, speed;  ///< SI (moisture: wet-basis fraction)
  std::string section;                                    ///< node, internode or ""
  std::vector<double> displacement, force;                ///< SI, as read
  FeatureValues features{};
};

/// One measured quantity of a load case: a curve feature or a test result, over replicates.
struct Measured {
  std::string name;  ///< feature ("peak_force") or flat test result ("shear.strength")
  std::string unit;  ///< SI symbol
  double mean = 0.0;
  double sd = 0.0;                       ///< NaN when the source gives none
  int n = 0;                             ///< replicates (0: not given)
  std::string origin;                    ///< "curves", or the summary's source
  std::vector<double> values;            ///< per replicate (curves only; NaN: absent in that one)
  std::vector<std::string> missing_ids;  ///< the replicates lacking it (curves only)
};

struct DatasetCase {
  std::string name;  ///< the subfolder
  std::string test;  ///< shear, bend, tension, compress, ...
  std::string description;
  std::filesystem::path folder;
  std::vector<SpecimenRecord> specimens;
  std::vector<Measured> measured;  ///< curve features first, then summaries

  const Measured* find(const std::string& name) const;
};

struct Dataset {
  std::string name, description;
  std::filesystem::path folder;
  std::vector<DatasetCase> cases;

  const DatasetCase* find(const std::string& name) const;
};

/// d₂(n): expected range of n independent standard normal samples (n ≥ 2).
double expected_normal_range(int n);

/// Reads a dataset folder (InputError naming file, line and key on bad input).
Dataset read_dataset(const std::filesystem::path& folder, const FeatureOptions& options = {});

}  // namespace stalk::diagnose
