#pragma once
// Outputs are never half-written: write to a temporary file beside the target, then rename.
#include <string>

namespace rockdem::io {

/// Writes content to path via a temporary file and rename(2); creates parent folders.
void write_file_atomically(const std::string& path, const std::string& content);

/// A temporary name beside path, for writers that need a file name (HDF5).
std::string temporary_path_for(const std::string& path);

/// Renames a finished temporary file onto its final path.
void commit_temporary(const std::string& temporary, const std::string& path);

}  // namespace rockdem::io
