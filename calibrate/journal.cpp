#include "calibrate/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rockdem::calibrate {
namespace {

// A line is "KEY<TAB>v1 v2 ... vn<TAB>n;" : the count and the final ';' reveal a torn write.
std::optional<std::pair<std::string, std::vector<double>>> parse_line(const std::string& line) {
  const auto tab1 = line.find('\t');
  const auto tab2 = line.rfind('\t');
  if (tab1 == std::string::npos || tab2 == tab1 || line.empty() || line.back() != ';')
    return std::nullopt;
  std::istringstream values(line.substr(tab1 + 1, tab2 - tab1 - 1));
  std::vector<double> v;
  for (std::string token; values >> token;) {
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') return std::nullopt;
    v.push_back(x);
  }
  const std::string count = line.substr(tab2 + 1, line.size() - tab2 - 2);
  if (count != std::to_string(v.size())) return std::nullopt;
  return std::make_pair(line.substr(0, tab1), std::move(v));
}

}  // namespace

Journal::Journal(std::string path) : path_(std::move(path)) {
  if (path_.empty()) return;
  std::ifstream in(path_);
  for (std::string line; std::getline(in, line);)
    if (auto entry = parse_line(line)) entries_[entry->first] = std::move(entry->second);
}

std::optional<std::vector<double>> Journal::find(const std::string& key) const {
  const std::lock_guard lock(mutex_);
  const auto it = entries_.find(key);
  if (it == entries_.end()) return std::nullopt;
  ++reused_;
  return it->second;
}

void Journal::record(const std::string& key, const std::vector<double>& values) {
  const std::lock_guard lock(mutex_);
  entries_[key] = values;
  if (path_.empty()) return;
  std::string line = key;
  line += '\t';
  char buffer[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%s%.17g", i ? " " : "", values[i]);
    line += buffer;
  }
  line += '\t';
  line += std::to_string(values.size());
  line += ";\n";
  const auto parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  // A torn line from an earlier kill has no newline: start on a fresh line so it stays torn.
  const bool needs_newline = [&] {
    std::ifstream in(path_, std::ios::binary | std::ios::ate);
    if (!in || in.tellg() == 0) return false;
    in.seekg(-1, std::ios::end);
    return in.get() != '\n';
  }();
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot open journal " + path_ + ": " + std::strerror(errno));
  const bool separated = !needs_newline || ::write(fd, "\n", 1) == 1;
  const ssize_t written = separated ? ::write(fd, line.data(), line.size()) : -1;
  const int synced = ::fsync(fd);
  ::close(fd);
  if (written != static_cast<ssize_t>(line.size()) || synced != 0)
    throw std::runtime_error("cannot write journal " + path_ + ": " + std::strerror(errno));
}

}  // namespace rockdem::calibrate
