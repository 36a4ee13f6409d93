#include "neighbor/verlet_list.h"

#include <algorithm>
#include <cmath>

namespace stalk::neighbor {

void VerletList::build(const std::vector<base::Vec3>& position, const std::vector<double>& reach,
                       std::vector<std::uint32_t>& first, std::vector<std::uint32_t>& second) {
  ++n_builds_;
  first.clear(), second.clear();
  const std::size_t n = position.size();
  if (n < 2) return;
  base::Vec3 lo = position[0], hi = position[0];
  double max_reach = 0.0;
  for (std::size_t a = 0; a < n; ++a) {
    lo = lo.cwiseMin(position[a]), hi = hi.cwiseMax(position[a]);
    max_reach = std::max(max_reach, reach[a]);
  }
  // Cell size: the largest cutoff; grown until the grid has at most ~4 cells per particle, so
  // a sparse cloud spread far apart cannot ask for a huge grid.
  double cell = std::max(2.0 * max_reach, 1e-12);
  std::int64_t dims[3];
  for (;;) {
    double n_cells = 1.0;
    for (int d = 0; d < 3; ++d) {
      dims[d] = static_cast<std::int64_t>((hi[d] - lo[d]) / cell) + 1;
      n_cells *= static_cast<double>(dims[d]);
    }
    if (n_cells <= 4.0 * static_cast<double>(n) + 64.0) break;
    cell *= 1.5;
  }
  const auto n_cells = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  const auto coord = [&](const base::Vec3& p, int d) {
    const auto c = static_cast<std::int64_t>((p[d] - lo[d]) / cell);
    return std::clamp<std::int64_t>(c, 0, dims[d] - 1);
  };
  if (cell_start_.capacity() < n_cells + 1) cell_start_.reserve(2 * n_cells + 2);  // headroom
  cell_start_.assign(n_cells + 1, 0);
  cell_of_.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    const auto c = static_cast<std::uint32_t>(
        (coord(position[a], 2) * dims[1] + coord(position[a], 1)) * dims[0] +
        coord(position[a], 0));
    cell_of_[a] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c)
    cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  // Counting sort, stable (ids stay ascending in each cell): cell_start_ serves as the
  // insertion cursor, which leaves each entry at the next cell's start; shifted back after.
  for (std::size_t a = 0; a < n; ++a) {
    const std::uint32_t c = cell_of_[a];
    sorted_[cell_start_[c]++] = static_cast<std::uint32_t>(a);
  }
  for (std::size_t c = n_cells; c > 0; --c)
    cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;

  for (std::size_t a = 0; a < n; ++a) {
    const base::Vec3& p = position[a];
    const std::int64_t cx = coord(p, 0), cy = coord(p, 1), cz = coord(p, 2);
    const std::size_t begin = first.size();
    for (std::int64_t z = std::max<std::int64_t>(cz - 1, 0); z <= std::min(cz + 1, dims[2] - 1);
         ++z)
      for (std::int64_t y = std::max<std::int64_t>(cy - 1, 0); y <= std::min(cy + 1, dims[1] - 1);
           ++y)
        for (std::int64_t x = std::max<std::int64_t>(cx - 1, 0); x <= std::min(cx + 1, dims[0] - 1);
             ++x) {
          const auto c = static_cast<std::size_t>((z * dims[1] + y) * dims[0] + x);
          for (std::uint32_t e = cell_start_[c]; e < cell_start_[c + 1]; ++e) {
            const std::uint32_t b = sorted_[e];
            if (b <= a) continue;
            const double cut = reach[a] + reach[b];
            if ((position[b] - p).squaredNorm() < cut * cut) {
              first.push_back(static_cast<std::uint32_t>(a));
              second.push_back(b);
            }
          }
        }
    std::sort(second.begin() + static_cast<std::ptrdiff_t>(begin), second.end());
  }
}

}  // namespace stalk::neighbor
