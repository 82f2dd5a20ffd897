#pragma once

#include <cstdint>

namespace rockdem::kernel {

// One step of splitmix64 (Steele, Lea and Flood 2014): a bijective 64-bit mixer, portable, so
// a seed gives the same numbers on every machine.
constexpr std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The top 53 bits of z as a uniform number in [0, 1).
constexpr double unit_interval(std::uint64_t z) { return static_cast<double>(z >> 11) * 0x1.0p-53; }

}  // namespace rockdem::kernel
