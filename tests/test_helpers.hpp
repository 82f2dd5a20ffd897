#pragma once
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>  // environ
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "calibrate/lab_config.hpp"
#include "io/config_node.hpp"

namespace rockdem::test_support {

inline calibrate::LabConfig lab_config(const std::string& yaml, calibrate::LabTest test) {
  return calibrate::read_lab_config(io::ConfigNode(YAML::Load(yaml), "<test>", ""), test);
}

/// A fresh, empty folder NAME under the build tree's test-scratch folder. Names are unique per
/// test, so tests running side by side never share one.
inline std::filesystem::path scratch(const std::string& name) {
  auto p = std::filesystem::path(ROCKDEM_TEST_SCRATCH) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct CommandResult {
  int exit_code;
  std::string output;
};

/// Runs the rockdem binary with arguments; returns its exit code and stderr+stdout.
inline CommandResult run_rockdem(const std::string& args) {
  const std::string cmd = std::string(ROCKDEM_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buffer[512];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// Starts the rockdem binary without waiting (for kill -9 tests); returns its process id.
inline pid_t spawn_rockdem(std::vector<std::string> args) {
  args.insert(args.begin(), ROCKDEM_BINARY);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, ROCKDEM_BINARY, nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

}  // namespace rockdem::test_support

namespace ts = rockdem::test_support;
