#pragma once

#include <cstdint>

namespace rockdem::kernel {

// One round of splitmix64 (Steele, Lea and Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A uniform number in [0, 1) for the pair (i, j) under `seed`: portable, and independent of
// the order in which pairs are visited. The seed is mixed before it meets the pair key; XOR-ing
// the raw seed into the key (as before stop 27) made seed s on pair (i, j) draw what seed s' drew
// on pair (i, j ^ (s ^ s')), so seeds that differ in their low bits relabelled one draw.
constexpr double pair_uniform(std::uint64_t seed, int i, int j) {
  const std::uint64_t key = static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32 |
                            static_cast<std::uint32_t>(j);
  const std::uint64_t z = splitmix64(splitmix64(splitmix64(seed) ^ key));
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

}  // namespace rockdem::kernel
