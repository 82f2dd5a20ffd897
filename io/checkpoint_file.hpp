#pragma once
// HDF5 checkpoints: the state a StateVisitor lists, one dataset per member under nested groups
// (h5dump or h5py show it). Written to a temporary file and renamed, so a run killed while
// writing keeps its previous checkpoint.
#include <functional>
#include <string>

#include "kernel/state_visitor.hpp"

namespace rockdem::io {

using StateFunction = std::function<void(kernel::StateVisitor&)>;

/// Saves what `visit` lists, with a format tag, atomically.
void write_checkpoint(const std::string& path, const StateFunction& visit);

/// Restores what `visit` lists. Throws io::InputError naming the file and the first member
/// that is missing, of the wrong shape or type, or does not fit the scene.
void read_checkpoint(const std::string& path, const StateFunction& visit);

}  // namespace rockdem::io
