#include "cs/render/frame.h"

namespace cs::render {

Frame::Frame(int w, int h, std::vector<Aov> channels)
    : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0.0f),
      aovs(std::move(channels)), aov_data(static_cast<std::size_t>(w) * h * aovs.size(), 0.0f) {}

}  // namespace cs::render
