#include "cs/core/mapping_function.h"

#include <cmath>

namespace cs::core {

int MappingFunction::last_index() const {
  if (imax) return *imax;
  return static_cast<int>(std::floor(kPi / spacing + 1e-9));
}

double MappingFunction::weight(int i) const {
  if (weights.empty()) return 1.0;
  return weights[static_cast<std::size_t>(i) % weights.size()];
}

Rgb MappingFunction::colour(int i) const {
  if (colours.empty()) return Rgb{1.0};
  return colours[static_cast<std::size_t>(i) % colours.size()];
}

namespace {

// Level log2(stride) of the hierarchy at prototype width `width`, without building it:
// maximum i sits at i * stride * spacing and takes the weight and colour of level-0 index
// i * stride.
MappingValue evaluate_strided(const MappingFunction& g, double alpha, int stride, double width) {
  Profile p = g.profile;
  p.width = width;
  const double spacing = g.spacing * stride;
  const double reach = p.support();
  const int last = g.last_index() / stride;
  // Only maxima within the prototype's support contribute; the ramp reaches to the right only.
  const int first = std::max(0, static_cast<int>(std::floor((alpha - reach) / spacing)));
  const int stop = std::min(last, static_cast<int>(std::ceil((alpha + reach) / spacing)));
  MappingValue v;
  Rgb colour_sum{0};
  for (int i = first; i <= stop; ++i) {
    const double w = g.weight(i * stride) * p(alpha - i * spacing);
    v.sum += w;
    colour_sum += w * (g.colour(i * stride) - g.gap);
  }
  v.rgb = g.gap + colour_sum;
  return v;
}

}  // namespace

MappingValue evaluate(const MappingFunction& g, double alpha) {
  return evaluate_strided(g, alpha, 1, g.profile.width);
}

MappingFunction hierarchy_level(const MappingFunction& g, int level, double width) {
  MappingFunction h = g;
  const int stride = 1 << level;
  h.spacing = g.spacing * stride;
  h.profile.width = width;
  h.imax = g.last_index() / stride;
  h.weights.clear();
  h.colours.clear();
  // Re-index weights and colours: maximum i of this level sits where maximum i*stride was.
  for (int i = 0; i <= *h.imax; ++i) {
    h.weights.push_back(g.weight(i * stride));
    h.colours.push_back(g.colour(i * stride));
  }
  return h;
}

int max_level(const MappingFunction& g) {
  return std::max(0, static_cast<int>(std::ceil(std::log2(kPi / g.spacing))));
}

MappingValue evaluate_at_level(const MappingFunction& g, double alpha, double lambda) {
  lambda = std::clamp(lambda, 0.0, static_cast<double>(max_level(g)));
  const int l = static_cast<int>(std::floor(lambda));
  const double t = lambda - l;
  const double width = g.profile.width * std::exp2(lambda);
  const MappingValue lo = evaluate_strided(g, alpha, 1 << l, width);
  if (t == 0.0) return lo;
  const MappingValue hi = evaluate_strided(g, alpha, 1 << (l + 1), width);
  return {lo.sum + t * (hi.sum - lo.sum), lo.rgb + t * (hi.rgb - lo.rgb)};
}

}  // namespace cs::core
