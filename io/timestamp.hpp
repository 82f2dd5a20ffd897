#pragma once
// The UTC time of day for provenance records, ISO 8601 ("2026-12-14T03:48:41Z").
#include <ctime>
#include <string>

namespace rockdem::io {

inline std::string utc_timestamp() {
  const std::time_t t = std::time(nullptr);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buffer;
}

}  // namespace rockdem::io
