#pragma once
// The viewer's readout of a curvature or draft map: the values under the cursor, from the
// channels it renders beside the map.
#include <optional>
#include <string>
#include <vector>

#include <cs/render/frame.h>

namespace cs::view {

// The channels a frame needs for the readout.
[[nodiscard]] const std::vector<render::Aov>& readout_channels();

// "k1 0.512  k2 -0.204  H 0.154  K -0.104  radius 1.95  draft 12.3 deg" at frame pixel
// (x, y) (the curvatures only where the surface has them there); nullopt off the surface
// or outside the frame, or where the frame lacks the channels.
[[nodiscard]] std::optional<std::string> readout(const render::Frame& frame, int x, int y);

}  // namespace cs::view
