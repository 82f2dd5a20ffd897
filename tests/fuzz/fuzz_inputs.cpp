#include "tests/fuzz/fuzz_inputs.hpp"

#include "calibrate/lab_config.hpp"
#include "calibrate/packing.hpp"
#include "calibrate/params_file.hpp"
#include "calibrate/target.hpp"
#include "cutting/cut_config.hpp"
#include "io/config_node.hpp"
#include "io/errors.hpp"
#include "io/stl_file.hpp"

namespace rockdem::fuzz {
namespace {

template <class Read>
void rejected_only_as_input_error(Read&& read) {
  try {
    read();
  } catch (const io::InputError&) {
  }
}

}  // namespace

void config_input(const std::string& bytes) {
  // A name in a folder that does not exist, so relative file keys never reach real files.
  const std::string name = "/nonexistent-fuzz-dir/input.yaml";
  rejected_only_as_input_error([&] {
    const io::ConfigNode root = io::ConfigNode::load_text(bytes, name);
    rejected_only_as_input_error(
        [&] { calibrate::read_lab_config(root, calibrate::LabTest::kUcs); });
    rejected_only_as_input_error(
        [&] { calibrate::read_lab_config(root, calibrate::LabTest::kBrazilian); });
    rejected_only_as_input_error([&] { calibrate::read_target(root); });
    rejected_only_as_input_error([&] { calibrate::read_params(root); });
    rejected_only_as_input_error([&] { cutting::read_cut_config(root); });
  });
}

void packing_input(const std::string& bytes) {
  rejected_only_as_input_error([&] { calibrate::parse_packing_text(bytes, "input.txt"); });
}

void stl_input(const std::string& bytes) {
  rejected_only_as_input_error([&] { io::parse_stl(bytes, "input.stl", 1e-3); });
}

}  // namespace rockdem::fuzz
