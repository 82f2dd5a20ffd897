#pragma once
// Particle states as HDF5 with an XDMF description that ParaView opens (File > Open the .xdmf,
// apply a Glyph filter scaled by "radius" to see spheres).
#include <string>
#include <vector>

#include "kernel/particles.hpp"

namespace rockdem::io {

struct SnapshotFields {
  std::vector<int> broken_bonds;           ///< bonds lost by each particle
  std::vector<kernel::Vec3> displacement;  ///< since the start [m]
};

/// Writes PATH.h5 and PATH.xdmf (base_path without extension); both atomically.
void write_particle_snapshot(const std::string& base_path, const kernel::Particles& particles,
                             const SnapshotFields& fields, double time);

}  // namespace rockdem::io
