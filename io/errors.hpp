#pragma once
#include <stdexcept>
#include <string>

namespace rockdem::io {

/// Bad user input: the message names the file, the key and the allowed range. Commands turn it
/// into exit code 2 before anything is written.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rockdem::io
