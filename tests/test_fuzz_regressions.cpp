// Replays the fuzz seeds and every input a fuzzer ever crashed on (tests/fuzz/regressions) in
// the ordinary suite, so a fixed crash stays fixed in the plain and the sanitized build.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "tests/fuzz/fuzz_inputs.hpp"

namespace {

namespace fs = std::filesystem;

int replay(const std::string& target, const std::function<void(const std::string&)>& input) {
  int count = 0;
  for (const char* kind : {"seeds", "regressions"}) {
    const fs::path dir = fs::path(ROCKDEM_SOURCE_DIR) / "tests/fuzz" / kind / target;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file() || entry.path().filename() == ".keep") continue;
      SCOPED_TRACE(entry.path().string());
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
      EXPECT_NO_THROW(input(bytes));
      ++count;
    }
  }
  return count;
}

}  // namespace

TEST(FuzzRegressions, ConfigReadersRejectOnlyWithInputErrors) {
  EXPECT_GE(replay("config", rockdem::fuzz::config_input), 6);
}

TEST(FuzzRegressions, PackingReaderRejectsOnlyWithInputErrors) {
  EXPECT_GE(replay("packing", rockdem::fuzz::packing_input), 1);
}

TEST(FuzzRegressions, StlReaderRejectsOnlyWithInputErrors) {
  EXPECT_GE(replay("stl", rockdem::fuzz::stl_input), 2);
}
