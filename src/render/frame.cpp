#include "cs/render/frame.h"

#include <algorithm>

namespace cs::render {

Frame::Frame(int w, int h, std::vector<Aov> channels)
    : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0.0f),
      aovs(std::move(channels)), aov_data(static_cast<std::size_t>(w) * h * aovs.size(), 0.0f) {}

void Frame::drop_aov(Aov a) {
  const auto it = std::find(aovs.begin(), aovs.end(), a);
  if (it == aovs.end()) return;
  const std::size_t c = static_cast<std::size_t>(it - aovs.begin()), n = aovs.size();
  std::vector<float> kept;
  kept.reserve(aov_data.size() / n * (n - 1));
  for (std::size_t i = 0; i < aov_data.size(); ++i)
    if (i % n != c) kept.push_back(aov_data[i]);
  aov_data = std::move(kept);
  aovs.erase(it);
}

}  // namespace cs::render
