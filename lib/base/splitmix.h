// splitmix64 (Steele, Lea & Flood 2014): a 64-bit mixing function whose outputs for successive
// inputs are independent enough to seed separate random streams. The same numbers on every
// platform, unlike the standard library's distributions.
#pragma once

#include <cstdint>

namespace stalk::base {

/// splitmix64 of x: the golden-ratio increment, then the finaliser.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace stalk::base
