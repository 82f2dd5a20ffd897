#pragma once
// STL surface meshes (ASCII or binary) for rigid tools. STL carries no unit: `scale` converts
// the file's numbers to metres (0.001 for a file in millimetres).
#include <string>

#include "kernel/tool_mesh.hpp"

namespace rockdem::io {

/// Reads, merges repeated corners, and checks that the surface is closed and consistently
/// oriented (reorienting it outward if all its facets face in). Throws io::InputError naming
/// the file (and the line for ASCII) on a truncated, empty, non-numeric or open mesh.
kernel::TriangleMesh read_stl(const std::string& path, double scale);
/// The same from the file's bytes in memory; `path` only names the source in messages.
kernel::TriangleMesh parse_stl(const std::string& bytes, const std::string& path, double scale);

/// Writes a binary STL (atomically), in metres times 1/scale.
void write_stl(const std::string& path, const kernel::TriangleMesh& mesh, double scale);

}  // namespace rockdem::io
