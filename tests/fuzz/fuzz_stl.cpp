// libFuzzer entry point: see fuzz_inputs.hpp and docs/reliability.md.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rockdem::fuzz::stl_input(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
