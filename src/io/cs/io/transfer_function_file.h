#pragma once
// Transfer functions from JSON files, in either of two forms:
//  - ours: {"points": [{"at": 0.0, "rgb": [0, 0, 0], "opacity": 0}, ...]}, positions in
//    [0, 1] of the window the function is laid over;
//  - ParaView's exported colour map (a list of one object with "RGBPoints": [x, r, g, b,
//    ...] and optionally "Points": [x, opacity, midpoint, sharpness, ...]), positions in
//    data values: they set the window, and opacity is linear in x (midpoint and sharpness
//    are not read); without "Points" opacity rises from 0 to 0.3 across the map.
#include <filesystem>

#include <cs/geom/transfer_function.h>

namespace cs::io {

// `lo`, `hi`: the window for our form (ParaView's carries its own). Throws IoError naming
// the file and the problem.
[[nodiscard]] geom::TransferFunction read_transfer_function(const std::filesystem::path& file, double lo, double hi);

}  // namespace cs::io
