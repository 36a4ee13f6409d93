// Candidate pairs for the step loop: every pair whose contact spheres come within a skin,
// |x_a − x_b| < r_c,a + r_c,b + s. The list stays valid until some particle has moved s/2
// since the build (then no pair outside it can have started to touch); the step loop checks
// that and rebuilds. A dense cell grid of cell size max(r_c,a + r_c,b) + s is filled by a
// counting sort each build; all buffers are kept between builds, so a rebuild allocates only
// when the system grows beyond what it held before.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/vec3.h"

namespace stalk::neighbor {

class VerletList {
 public:
  /// Pairs (first[k], second[k]), first < second, sorted, of all particles closer than
  /// reach_a + reach_b, reach = contact radius + s/2. Replaces the contents of both outputs.
  void build(const std::vector<base::Vec3>& position, const std::vector<double>& reach,
             std::vector<std::uint32_t>& first, std::vector<std::uint32_t>& second);

  /// Number of builds so far.
  std::size_t n_builds() const { return n_builds_; }

 private:
  std::vector<std::uint32_t> cell_start_;  ///< per cell, first entry in sorted_ (+ sentinel)
  std::vector<std::uint32_t> cell_of_;     ///< per particle, its cell
  std::vector<std::uint32_t> sorted_;      ///< particle ids grouped by cell, ascending in each
  std::size_t n_builds_ = 0;
};

}  // namespace stalk::neighbor
