#pragma once
// Anti-aliasing levels per pixel for the CPU renderer (spec section 4), taken as a GPU
// takes dFdxFine/dFdyFine: the difference of the pattern arguments to the other pixel of
// the same 2x2 quad (quads counted from the bottom-left, as GL counts), evaluated on the
// same surface, so that both backends pick the same level.
#include <optional>
#include <utility>

#include <cs/core/shading_model.h>

namespace cs::render {

// The column and row (row 0 at the top) of the quad partners of pixel (x, y), and the
// ones on the other side, for where a partner is off the image.
struct QuadPartners {
  int x, y;              // partner along x (same row), along y (same column)
  int other_x, other_y;  // the neighbours on the other side
};
[[nodiscard]] QuadPartners quad_partners(int x, int y, int width, int height);

// Levels from the arguments at the pixel and at its partners (nullopt: off the object).
[[nodiscard]] core::Levels pixel_levels(const core::PatternArguments& at,
                                        const std::optional<core::PatternArguments>& along_x,
                                        const std::optional<core::PatternArguments>& along_y,
                                        const core::ShadingParams& params, double min_spacing_px);

}  // namespace cs::render
