#pragma once
// A one-line progress display on a terminal (stderr), silent otherwise.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace rockdem::io {

class Progress {
 public:
  explicit Progress(std::string label) : label_(std::move(label)), enabled_(::isatty(2)) {}
  ~Progress() { finish(); }
  /// Redraws at most 5 times a second.
  void update(const std::string& status) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    std::fprintf(stderr, "\r%s: %s\033[K", label_.c_str(), status.c_str());
    drawn_ = true;
  }
  void finish() {
    if (drawn_) std::fprintf(stderr, "\r\033[K");
    drawn_ = false;
  }

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace rockdem::io
