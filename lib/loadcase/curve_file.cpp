#include "loadcase/curve_file.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "base/units.h"

namespace stalk::loadcase {
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    const auto first = cell.find_first_not_of(" \t\r\"");
    const auto last = cell.find_last_not_of(" \t\r\"");
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  return cells;
}

bool read_curve_file(const std::filesystem::path& folder, std::vector<double>& d,
                     std::vector<double>& f) {
  d.clear(), f.clear();
  std::ifstream in(folder / "curve.csv");
  std::string line;
  if (!in || !std::getline(in, line)) return false;
  const std::vector<std::string> header = csv_cells(line);
  const auto cd = std::find(header.begin(), header.end(), "displacement");
  const auto cf = std::find(header.begin(), header.end(), "force");
  if (cd == header.end() || cf == header.end()) return false;
  const auto i = static_cast<std::size_t>(cd - header.begin());
  const auto j = static_cast<std::size_t>(cf - header.begin());
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    double x = 0, y = 0;
    if (i < cells.size() && j < cells.size() && base::parse_number(cells[i], x) &&
        base::parse_number(cells[j], y) && (d.empty() || x > d.back()))
      d.push_back(x), f.push_back(y);
  }
  return d.size() >= 2;
}

Curve curve_of(const std::vector<double>& d, const std::vector<double>& f) {
  Curve c;
  c.time = d, c.displacement = d, c.force = f;
  const std::size_t n = d.size();
  c.fx.assign(n, 0.0), c.fy.assign(n, 0.0), c.fz.assign(n, 0.0), c.broken.assign(n, 0);
  c.kinetic.assign(n, 0.0), c.bond_strain.assign(n, 0.0), c.external_work.assign(n, 0.0);
  return c;
}

}  // namespace stalk::loadcase
