#pragma once
// What each fuzz target does with one input, shared by the libFuzzer mains and by the test that
// replays the seeds and every crash ever found (tests/fuzz/regressions). A reader may reject an
// input only with io::InputError; any other exception, crash or sanitizer report is a bug.
#include <string>

namespace rockdem::fuzz {

/// YAML text through the loader and every reader of a config-like file (UCS and Brazilian
/// configs, calibration targets, parameter files, cutting cases).
void config_input(const std::string& bytes);
/// "x y z r" packing rows.
void packing_input(const std::string& bytes);
/// ASCII or binary STL bytes.
void stl_input(const std::string& bytes);

}  // namespace rockdem::fuzz
