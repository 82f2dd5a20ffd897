#pragma once
// Content hashes for provenance and restart checks: FNV-1a, 64 bits, as 16 hex digits. Not
// cryptographic; it tells whether the inputs are byte for byte the ones a result came from.
#include <string>
#include <vector>

namespace rockdem::io {

std::string fnv1a_hex(const std::string& bytes);

/// The hash of a file's bytes; "missing" if it cannot be read.
std::string file_hash(const std::string& path);

/// One hash over several files' bytes (in order) and a text (the command line's overrides).
std::string inputs_hash(const std::vector<std::string>& files, const std::string& extra);

}  // namespace rockdem::io
