#include "io/content_hash.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>

namespace rockdem::io {
namespace {

constexpr std::uint64_t kOffset = 1469598103934665603ULL, kPrime = 1099511628211ULL;

std::uint64_t mix(std::uint64_t h, const std::string& bytes) {
  for (unsigned char ch : bytes) h = (h ^ ch) * kPrime;
  return h;
}

std::string hex(std::uint64_t h) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

bool read_all(const std::string& path, std::string* bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

}  // namespace

std::string fnv1a_hex(const std::string& bytes) { return hex(mix(kOffset, bytes)); }

std::string file_hash(const std::string& path) {
  std::string bytes;
  return read_all(path, &bytes) ? fnv1a_hex(bytes) : "missing";
}

std::string inputs_hash(const std::vector<std::string>& files, const std::string& extra) {
  std::uint64_t h = kOffset;
  for (const auto& f : files) {
    std::string bytes;
    h = mix(h, read_all(f, &bytes) ? bytes : std::string("missing:") + f);
    h = mix(h, std::string(1, '\0'));  // so that moving bytes between files changes the hash
  }
  return hex(mix(h, extra));
}

}  // namespace rockdem::io
