#pragma once

#include <cstdint>

#include "kernel/splitmix64.hpp"

namespace rockdem::kernel {

// A uniform number in [0, 1) for the pair (i, j) under `seed`: portable, and independent of
// the order in which pairs are visited. The seed is mixed before it meets the pair key; XOR-ing
// the raw seed into the key (as before stop 27) made seed s on pair (i, j) draw what seed s' drew
// on pair (i, j ^ (s ^ s')), so seeds that differ in their low bits relabelled one draw.
constexpr double pair_uniform(std::uint64_t seed, int i, int j) {
  const std::uint64_t key = static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32 |
                            static_cast<std::uint32_t>(j);
  return unit_interval(splitmix64(splitmix64(splitmix64(seed) ^ key)));
}

}  // namespace rockdem::kernel
