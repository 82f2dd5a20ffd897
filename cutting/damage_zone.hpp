#pragma once
// How far a cut's damage reaches: the broken bonds' spread across the cut and below the
// surface, and how close they come to the block's held layers (whether the boundary can
// have taken part in the fracture, not only in the elastic field).
#include <vector>

#include "cutting/cut_config.hpp"
#include "kernel/simulation.hpp"

namespace rockdem::cutting {

struct DamageZone {
  int breaks = 0;               ///< broken bonds measured
  double lateral_p95 = 0;       ///< 95 % of the breaks lie within this of the nearest track [m]
  double lateral_max = 0;       ///< the farthest break from the nearest track [m]
  double depth_p95 = 0;         ///< 95 % of the breaks lie within this below the top surface [m]
  double depth_max = 0;         ///< the deepest break below the top surface [m]
  double side_clearance = 0;    ///< from the outermost break to the held side layer, or to
                                ///< the side face when the sides are free [m]
  double bottom_clearance = 0;  ///< from the deepest break to the held bottom layer [m]
};

/// `side_layer`, `bottom_layer`: the held layers' thicknesses [m]; `tracks`: y of each pass
/// [m]. Block frame as in the cut scene: y across (faces at ±width/2), z up (held bottom layer
/// from 0, top at height).
DamageZone measure_damage_zone(const std::vector<kernel::BondBreak>& breaks,
                               const std::vector<double>& tracks, const BlockConfig& block,
                               double side_layer, double bottom_layer);

}  // namespace rockdem::cutting
