#pragma once
// A specimen: a packing in its container, in physical units, in spatial order.
#include <cstdint>
#include <string>

#include "calibrate/lab_config.hpp"
#include "calibrate/packing.hpp"

namespace rockdem::calibrate {

struct Specimen {
  Container container;  ///< physical dimensions [m]
  Packing packing;      ///< [m]
  PackingReport report;
  double mean_radius;  ///< [m]
};

/// Memory the kernel needs per particle, bonds and contacts included (measured: ~1.3 kB) [B].
inline constexpr double kBytesPerParticle = 2048.0;

/// Number of particles a random or lattice specimen will hold (before generating it).
double estimate_particle_count(const SpecimenConfig& c);

/// Empty if `particles` fit in this machine's memory; otherwise why not (estimated before
/// anything is allocated).
std::string memory_problem(double particles);

/// Generates (or reads from the cache, or imports) the specimen. Throws io::InputError if it
/// would not fit in memory, naming the config file and key.
Specimen build_specimen(const SpecimenConfig& c, const std::string& config_file);

/// Reorders spheres by cells of 2 r_max in slabs (z, y, x) so neighbours sit close in memory.
void sort_spatially(Packing& p);
/// Reorders spheres along a Morton (Z-order) curve through the same cells: neighbours in all
/// three directions stay closer in memory than in slabs, which matters once the specimen is
/// far larger than the caches.
void sort_morton(Packing& p);
/// The Z-order index of integer cell coordinates (the low 21 bits of each) [-].
std::uint64_t morton_code(std::uint64_t x, std::uint64_t y, std::uint64_t z);
/// Puts the spheres in a seeded random order (the worst case for caches; benchmarks only).
void shuffle(Packing& p, std::uint64_t seed);

}  // namespace rockdem::calibrate
