// Pedestrian positions packed for a page: each coordinate quantised to 16 bits over a box around
// the walkable region and every position (step q = longer side / 65535: 1.5 mm for 100 m), stored
// little-endian as (x, y) pairs, pedestrian after pedestrian in Playback order, frame after frame.
// 4 bytes per pedestrian and frame; the page turns a value v back into box.min + q·v.
#pragma once

#include <string>

#include "view/playback.hpp"

namespace pedroute {

struct PackedPositions {
  Box box;            // box.min is the origin of the quantised coordinates
  double q = 0.0;     // metres per step
  std::string bytes;  // 4 bytes per (pedestrian, frame)
};

PackedPositions pack_positions(const Playback& playback);

}  // namespace pedroute
