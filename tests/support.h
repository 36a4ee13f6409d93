// Shared helpers of the test suite: one tolerance helper, and specimen loading.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include "base/vec3.h"
#include "config/document.h"
#include "material/material.h"
#include "specimen/specimen.h"

namespace stalk::test {

inline const std::filesystem::path kSourceDir = STALK_SOURCE_DIR;

/// |measured − expected| ≤ rel · |expected| (or ≤ rel when expected is 0).
inline bool close_rel(double measured, double expected, double rel) {
  const double scale = expected == 0.0 ? 1.0 : std::abs(expected);
  return std::abs(measured - expected) <= rel * scale;
}

/// Equal to the last bit, the sign of a zero included (== takes −0 for +0).
inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
inline bool same_bits(const base::Vec3& a, const base::Vec3& b) {
  return same_bits(a[0], b[0]) && same_bits(a[1], b[1]) && same_bits(a[2], b[2]);
}
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

#define STALK_CHECK_REL(measured, expected, rel)                                             \
  do {                                                                                       \
    const double stalk_m_ = (measured), stalk_e_ = (expected);                               \
    INFO(#measured " = " << stalk_m_ << ", expected " << stalk_e_ << " within " << (rel)*100 \
                         << " %");                                                           \
    CHECK(::stalk::test::close_rel(stalk_m_, stalk_e_, (rel)));                              \
  } while (0)

/// Distance from p to the ellipse x²/a² + y²/b² = 1: dense sampling of the angle, refined by
/// ternary search; independent of the placement code.
inline double distance_to_ellipse(const base::Vec2& p, double a, double b) {
  constexpr int kSamples = 20000;
  constexpr double kTwoPi = 2 * 3.14159265358979323846;
  const auto f = [&](double t) {
    return (base::Vec2(a * std::cos(t), b * std::sin(t)) - p).norm();
  };
  double best = 1e300, best_t = 0;
  for (int k = 0; k < kSamples; ++k) {
    const double t = kTwoPi * k / kSamples;
    if (const double d = f(t); d < best) best = d, best_t = t;
  }
  double lo = best_t - kTwoPi / kSamples, hi = best_t + kTwoPi / kSamples;
  for (int it = 0; it < 100; ++it) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (f(m1) < f(m2))
      hi = m2;
    else
      lo = m1;
  }
  return f(lo);
}

/// A specimen file of the source tree (relative to specimens/), with optional overrides.
inline config::Document specimen_document(const std::string& file,
                                          std::initializer_list<std::string> overrides = {}) {
  auto doc = config::Document::load_file(kSourceDir / "specimens" / file);
  for (const auto& o : overrides)
    doc.apply_override(o);
  return doc;
}

/// A specimen of tests/data/.
inline config::Document test_document(const std::string& file) {
  return config::Document::load_file(kSourceDir / "tests" / "data" / file);
}

/// A specimen written inline; materials come from the built-in library.
inline config::Document inline_document(const std::string& yaml) {
  return config::Document::load_text(yaml, "inline.yaml", kSourceDir / "specimens");
}

inline specimen::Specimen build_document(const config::Document& doc) {
  return specimen::build(specimen::read_spec(doc, material::Library()));
}

/// A file's bytes ("" when it cannot be read).
inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The JSON document of a file the test requires.
inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

/// The folders this process's tests made, removed when the process ends. Set
/// STALK_KEEP_TEST_FOLDERS to keep them (to look at a failing test's files).
struct MadeFolders {
  std::vector<std::filesystem::path> dirs;
  ~MadeFolders() {
    if (std::getenv("STALK_KEEP_TEST_FOLDERS") != nullptr) return;
    std::error_code ignored;
    for (const auto& dir : dirs)
      std::filesystem::remove_all(dir, ignored);
  }
};

inline MadeFolders& made_folders() {
  static MadeFolders folders;
  return folders;
}

/// A fresh, empty folder for one test, unique to this process so suites can run side by side,
/// and removed with everything in it when the process ends.
inline std::filesystem::path fresh_folder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("stalk-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  made_folders().dirs.push_back(dir);
  return dir;
}

/// Number of connected groups of particles of one station, joined by bonds within it.
inline int components_in_station(const specimen::Specimen& s, int station) {
  const auto& ps = s.particles;
  std::vector<int> parent(ps.size());
  for (std::size_t k = 0; k < parent.size(); ++k)
    parent[k] = static_cast<int>(k);
  const auto root = [&](int x) {
    while (parent[x] != x)
      x = parent[x];
    return x;
  };
  for (std::size_t k = 0; k < s.bonds.size(); ++k)
    if (ps.station[s.bonds.i[k]] == station && ps.station[s.bonds.j[k]] == station)
      parent[root(static_cast<int>(s.bonds.i[k]))] = root(static_cast<int>(s.bonds.j[k]));
  int n = 0;
  for (std::size_t k = 0; k < ps.size(); ++k)
    n += ps.station[k] == station && root(static_cast<int>(k)) == static_cast<int>(k);
  return n;
}

}  // namespace stalk::test
