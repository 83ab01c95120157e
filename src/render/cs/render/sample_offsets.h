#pragma once
// Where in a pixel each sample of supersampling lies: one sequence for both backends, so that
// their samples (and so their images) agree.
#include <utility>

namespace cs::render {

// Sub-pixel offset of sample s in [0, 1)^2: the centre for s = 0, then the R2
// low-discrepancy sequence, which covers the pixel evenly for any sample count.
[[nodiscard]] std::pair<double, double> sample_offset(int s);

}  // namespace cs::render
