#include "cs/geom/scalar_volume.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace cs::geom {
namespace {

// The trilinear blend of `at(i, j, k)` (a value or a gradient) at index point g inside a
// grid of `dims` samples.
template <class T, class At>
T trilinear(const glm::ivec3& dims, const Vec3& g, At at) {
  const glm::ivec3 c = glm::min(glm::ivec3(g), dims - 2);
  const Vec3 f = g - Vec3(c);
  T v(0);
  for (int corner = 0; corner < 8; ++corner) {
    const int ox = corner & 1, oy = (corner >> 1) & 1, oz = (corner >> 2) & 1;
    const double w = (ox ? f.x : 1 - f.x) * (oy ? f.y : 1 - f.y) * (oz ? f.z : 1 - f.z);
    if (w != 0) v += w * T(at(c.x + ox, c.y + oy, c.z + oz));
  }
  return v;
}

}  // namespace

ScalarVolume::ScalarVolume(const glm::ivec3& dims, std::vector<float> values, const glm::dmat4& index_to_world,
                           std::string name)
    : dims_(dims), values_(std::move(values)), to_world_(index_to_world), name_(std::move(name)) {
  if (dims.x < 2 || dims.y < 2 || dims.z < 2) throw std::invalid_argument(name_ + ": a volume needs at least 2 samples an axis");
  const std::size_t n = static_cast<std::size_t>(dims.x) * dims.y * dims.z;
  if (values_.size() != n)
    throw std::invalid_argument(name_ + ": " + std::to_string(values_.size()) + " samples for a grid of " + std::to_string(n));
  const double det = glm::determinant(glm::dmat3(to_world_));
  if (!(std::abs(det) > 0) || !std::isfinite(det)) throw std::invalid_argument(name_ + ": the index-to-world map is singular");
  to_index_ = glm::inverse(to_world_);
  gradient_map_ = glm::transpose(glm::dmat3(to_index_));
  range_ = {INFINITY, -INFINITY};
  for (float v : values_)
    if (std::isfinite(v)) range_ = {std::min(range_.first, v), std::max(range_.second, v)};
}

float ScalarVolume::sample(int i, int j, int k) const {
  i = std::clamp(i, 0, dims_.x - 1);
  j = std::clamp(j, 0, dims_.y - 1);
  k = std::clamp(k, 0, dims_.z - 1);
  return values_[(static_cast<std::size_t>(k) * dims_.y + j) * dims_.x + i];
}

std::optional<double> ScalarVolume::at_index(const Vec3& g) const {
  if (!(g.x >= 0 && g.y >= 0 && g.z >= 0 && g.x <= dims_.x - 1 && g.y <= dims_.y - 1 && g.z <= dims_.z - 1))
    return std::nullopt;
  return trilinear<double>(dims_, g, [this](int i, int j, int k) { return sample(i, j, k); });
}

Vec3 ScalarVolume::gradient_at_index(const Vec3& g) const {
  return gradient_map_ * index_gradient(g);  // d/dworld = (d index / d world)^T d/dindex
}

Vec3 ScalarVolume::index_gradient(const Vec3& g) const {
  if (!gradients_.empty()) return stored_gradient(g);
  Vec3 d;
  for (int a = 0; a < 3; ++a) {
    Vec3 lo = g, hi = g;
    lo[a] = std::max(0.0, g[a] - 0.5);
    hi[a] = std::min(static_cast<double>(dims_[a] - 1), g[a] + 0.5);
    const auto fl = at_index(lo), fh = at_index(hi);
    d[a] = fl && fh && hi[a] > lo[a] ? (*fh - *fl) / (hi[a] - lo[a]) : 0.0;
  }
  return d;
}

Vec3 ScalarVolume::stored_gradient(const Vec3& g) const {
  return trilinear<Vec3>(dims_, glm::clamp(g, Vec3(0), Vec3(dims_ - 1)), [this](int i, int j, int k) {
    return gradients_[(static_cast<std::size_t>(k) * dims_.y + j) * dims_.x + i];
  });
}

void ScalarVolume::set_gradient_filter(GradientFilter filter) {
  filter_ = filter;
  gradients_.clear();
  gradients_.shrink_to_fit();
  if (filter == GradientFilter::Central) return;
  gradients_.resize(values_.size());
  const glm::ivec3 n = dims_;
  // Along axis a at sample s: (f(s + e_a) - f(s - e_a)) / 2, one-sided at the borders; Sobel
  // weighs the 3x3 neighbours across the axis by (1 2 1) x (1 2 1) / 16.
  const auto difference = [&](glm::ivec3 s, int a) {
    glm::ivec3 lo = s, hi = s;
    lo[a] = std::max(0, s[a] - 1);
    hi[a] = std::min(n[a] - 1, s[a] + 1);
    return (sample(hi.x, hi.y, hi.z) - sample(lo.x, lo.y, lo.z)) / static_cast<double>(hi[a] - lo[a]);
  };
  std::size_t i = 0;
  for (int z = 0; z < n.z; ++z)
    for (int y = 0; y < n.y; ++y)
      for (int x = 0; x < n.x; ++x, ++i) {
        const glm::ivec3 s{x, y, z};
        Vec3 d;
        for (int a = 0; a < 3; ++a) {
          if (filter == GradientFilter::CentralPrecomputed) {
            d[a] = difference(s, a);
            continue;
          }
          const int b = (a + 1) % 3, c = (a + 2) % 3;
          double sum = 0;
          for (int db = -1; db <= 1; ++db)
            for (int dc = -1; dc <= 1; ++dc) {
              glm::ivec3 q = s;
              q[b] = std::clamp(s[b] + db, 0, n[b] - 1);
              q[c] = std::clamp(s[c] + dc, 0, n[c] - 1);
              sum += (2 - std::abs(db)) * (2 - std::abs(dc)) * difference(q, a);
            }
          d[a] = sum / 16;
        }
        gradients_[i] = glm::vec3(d);
      }
}

std::optional<GradientFilter> parse_gradient_filter(const std::string& name) {
  if (name == "central") return GradientFilter::Central;
  if (name == "central-precomputed") return GradientFilter::CentralPrecomputed;
  if (name == "sobel") return GradientFilter::Sobel;
  return std::nullopt;
}

std::optional<IntegerCoding> integer_coding(const ScalarVolume& v) {
  const auto [lo, hi] = v.range();
  if (!(hi >= lo)) return std::nullopt;
  const double step = v.value_step() > 0 ? v.value_step() : 1.0;
  if (!((hi - lo) / step <= 65535.0)) return std::nullopt;
  for (float x : v.values()) {
    const double code = (x - lo) / step;
    if (!(std::abs(code - std::round(code)) <= 1e-4)) return std::nullopt;
  }
  return IntegerCoding{step, lo, (hi - lo) / step <= 255.0 ? 8 : 16};
}

Bounds ScalarVolume::bounds() const {
  Bounds b{Vec3{INFINITY}, Vec3{-INFINITY}};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec4 c{corner & 1 ? dims_.x - 1 : 0, corner & 2 ? dims_.y - 1 : 0, corner & 4 ? dims_.z - 1 : 0, 1};
    const Vec3 w(to_world_ * c);
    b.lo = glm::min(b.lo, w);
    b.hi = glm::max(b.hi, w);
  }
  return b;
}

double marschner_lobb(const Vec3& p) {
  // Marschner and Lobb 1994: (1 - sin(pi z / 2) + alpha (1 + rho_r(r))) / (2 (1 + alpha)),
  // rho_r(r) = cos(2 pi f_M cos(pi r / 2)), r = sqrt(x^2 + y^2), on [-1, 1]^3.
  constexpr double f_m = 6, alpha = 0.25, pi = 3.14159265358979323846;
  const double r = std::hypot(p.x, p.y);
  const double rho = std::cos(2 * pi * f_m * std::cos(pi * r / 2));
  return (1 - std::sin(pi * p.z / 2) + alpha * (1 + rho)) / (2 * (1 + alpha));
}

double default_iso(const std::string& name) { return name == "marschner-lobb" ? 0.5 : 0.0; }

std::vector<std::string> analytic_volume_names() { return {"marschner-lobb", "sphere-sdf", "torus-sdf"}; }

std::optional<ScalarVolume> analytic_volume(const std::string& name, int n) {
  Bounds box;
  double (*f)(const Vec3&) = nullptr;
  if (name == "marschner-lobb") {
    box = {{-1, -1, -1}, {1, 1, 1}};
    f = marschner_lobb;
  } else if (name == "sphere-sdf") {
    box = {{-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5}};
    f = [](const Vec3& p) { return glm::length(p) - 1.0; };
  } else if (name == "torus-sdf") {
    box = {{-1.5, -1.5, -0.6}, {1.5, 1.5, 0.6}};
    f = [](const Vec3& p) { return std::hypot(std::hypot(p.x, p.y) - 1.0, p.z) - 0.4; };
  } else {
    return std::nullopt;
  }
  if (n < 2 || n > 1024) throw std::invalid_argument("an analytic volume takes 2 to 1024 samples an axis");
  const Vec3 spacing = (box.hi - box.lo) / double(n - 1);
  std::vector<float> v(static_cast<std::size_t>(n) * n * n);
  std::size_t i = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) v[i++] = static_cast<float>(f(box.lo + Vec3(x, y, z) * spacing));
  glm::dmat4 m(1.0);
  m[0][0] = spacing.x, m[1][1] = spacing.y, m[2][2] = spacing.z;
  m[3] = glm::dvec4(box.lo, 1);
  return ScalarVolume({n, n, n}, std::move(v), m, name);
}

}  // namespace cs::geom
