#pragma once
// The archive side of checkpoints. A class lists its evolving state once, member by member,
// in a visit_state(StateVisitor&) function; the same list saves and restores it, so the two
// can never disagree (the way Boost.Serialization's `ar & member` works). The kernel knows
// nothing of the file format: io/checkpoint_file implements this for HDF5.
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "kernel/vec.hpp"

namespace rockdem::kernel {

class StateVisitor {
 public:
  virtual ~StateVisitor() = default;
  /// True when values are read into the members, false when they are written out.
  virtual bool loading() const = 0;
  /// Members listed inside `body` belong to a named group (nested names, "bonds/shear").
  virtual void group(const std::string& name, const std::function<void()>& body) = 0;
  virtual void value(const char* name, double& v) = 0;
  virtual void value(const char* name, long& v) = 0;
  virtual void value(const char* name, Vec3& v) = 0;
  virtual void array(const char* name, std::vector<double>& v) = 0;
  virtual void array(const char* name, std::vector<long>& v) = 0;
  virtual void array(const char* name, std::vector<int>& v) = 0;
  virtual void array(const char* name, std::vector<unsigned char>& v) = 0;
  virtual void array(const char* name, std::vector<Vec3>& v) = 0;
  virtual void array(const char* name, std::vector<Eigen::Quaterniond>& v) = 0;
  /// A text (an input hash, a version); loading reads the stored one.
  virtual void text(const char* name, std::string& v) = 0;

  // Conveniences over the virtual members for the kernel's other scalar types.
  void value(const char* name, int& v) {
    long w = v;
    value(name, w);
    v = static_cast<int>(w);
  }
  void value(const char* name, bool& v) {
    long w = v;
    value(name, w);
    v = w != 0;
  }
};

/// Thrown by a loading visitor when the stored state does not fit the scene it is loaded into
/// (another case, another version); the message says what differs.
class StateMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rockdem::kernel
