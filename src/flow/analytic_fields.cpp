#include "cs/flow/analytic_fields.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/common.hpp>

namespace cs::flow {
namespace {
bool inside(const geom::Bounds& b, const Vec3& p) {
  return p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y && p.z >= b.lo.z && p.z <= b.hi.z;
}
bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

std::optional<Vec3> AbcFlow::at(const Vec3& p, double) const {
  if (!inside(domain(), p)) return std::nullopt;
  return Vec3{a_ * std::sin(p.z) + c_ * std::cos(p.y), b_ * std::sin(p.x) + a_ * std::cos(p.z),
              c_ * std::sin(p.y) + b_ * std::cos(p.x)};
}
geom::Bounds AbcFlow::domain() const { return {{0, 0, 0}, {2 * core::kPi, 2 * core::kPi, 2 * core::kPi}}; }

std::optional<Vec3> Tornado::at(const Vec3& p, double) const {
  if (!inside(domain(), p)) return std::nullopt;
  const double x = p.x, y = p.y, z = p.z;
  const double xc = 0.5 + 0.1 * std::sin(0.04 * time_ + 10.0 * z);  // the core wanders with height
  const double yc = 0.5 + 0.1 * std::cos(0.03 * time_ + 3.0 * z);
  const double r = 0.1 + 0.4 * z * z + 0.1 * z * std::sin(8.0 * z);  // core radius grows upwards
  const double r2 = 0.2 + 0.1 * z;
  double d = std::hypot(x - xc, y - yc);
  double scale = std::abs(r - d);
  scale = scale > r2 ? 0.8 - scale : 1.0;
  const double z0 = std::max(0.0, 0.1 * (0.1 - d * z));
  d = std::sqrt(d * d + z0 * z0);
  scale = (r + r2 - d) * scale / (d + 1e-6) / (1.0 + z);
  return Vec3{scale * (y - yc) + 0.1 * (x - xc), -scale * (x - xc) + 0.1 * (y - yc), scale * z0};
}

std::optional<Vec3> DoubleGyre::at(const Vec3& p, double t) const {
  if (!inside(domain(), p)) return std::nullopt;
  const double s = eps_ * std::sin(omega_ * t);
  const double a = s, b = 1 - 2 * s;
  const double f = a * p.x * p.x + b * p.x, df = 2 * a * p.x + b;
  const double pi = core::kPi;
  return Vec3{-pi * a_ * std::sin(pi * f) * std::cos(pi * p.y), pi * a_ * std::cos(pi * f) * std::sin(pi * p.y) * df, 0};
}

GridField::GridField(const Vec3& origin, const Vec3& spacing, const glm::ivec3& dims, std::vector<Vec3> values,
                     std::vector<unsigned char> mask, std::string name)
    : origin_(origin), spacing_(spacing), dims_(dims), values_(std::move(values)), mask_(std::move(mask)),
      name_(std::move(name)) {
  if (!(spacing.x > 0 && spacing.y > 0 && spacing.z > 0)) throw std::invalid_argument(name_ + ": grid spacing must be positive");
  check();
}

GridField::GridField(std::array<std::vector<double>, 3> axes, std::vector<Vec3> values, std::vector<unsigned char> mask,
                     std::string name)
    : dims_(static_cast<int>(axes[0].size()), static_cast<int>(axes[1].size()), static_cast<int>(axes[2].size())),
      axes_(std::move(axes)), values_(std::move(values)), mask_(std::move(mask)), name_(std::move(name)) {
  for (int a = 0; a < 3; ++a) {
    const auto& x = axes_[static_cast<std::size_t>(a)];
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!std::isfinite(x[i]) || (i > 0 && !(x[i] > x[i - 1])))
        throw std::invalid_argument(name_ + ": the coordinates of axis " + std::to_string(a) + " must increase strictly");
    if (!x.empty()) {
      origin_[a] = x.front();
      spacing_[a] = (x.back() - x.front()) / static_cast<double>(std::max<std::size_t>(1, x.size() - 1));
    }
  }
  check();
}

void GridField::check() const {
  if (dims_.x < 2 || dims_.y < 2 || dims_.z < 2) throw std::invalid_argument(name_ + ": a grid needs at least 2 samples an axis");
  const std::size_t n = static_cast<std::size_t>(dims_.x) * dims_.y * dims_.z;
  if (values_.size() != n)
    throw std::invalid_argument(name_ + ": " + std::to_string(values_.size()) + " vectors for a grid of " + std::to_string(n));
  if (!mask_.empty() && mask_.size() != n) throw std::invalid_argument(name_ + ": mask size does not match the grid");
}

GridField GridField::sample(const VectorField& field, const geom::Bounds& box, const glm::ivec3& dims) {
  const Vec3 spacing = (box.hi - box.lo) / Vec3(dims - 1);
  std::vector<Vec3> values;
  std::vector<unsigned char> mask;
  bool masked = false;
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i) {
        const auto v = field.at(box.lo + Vec3(i, j, k) * spacing, 0);
        values.push_back(v.value_or(Vec3{0}));
        mask.push_back(v ? 1 : 0);
        masked = masked || !v;
      }
  if (!masked) mask.clear();
  return GridField(box.lo, spacing, dims, std::move(values), std::move(mask), field.name() + "-sampled");
}

geom::Bounds GridField::domain() const { return {origin_, origin_ + spacing_ * Vec3(dims_ - 1)}; }

bool GridField::locate(int axis, double x, int& cell, double& fraction) const {
  const int n = dims_[axis];
  const auto& coords = axes_[static_cast<std::size_t>(axis)];
  if (coords.empty()) {
    const double g = (x - origin_[axis]) / spacing_[axis];
    if (!(g >= 0 && g <= n - 1)) return false;
    cell = std::min(static_cast<int>(g), n - 2);  // the last cell on the far face
    fraction = g - cell;
    return true;
  }
  if (!(x >= coords.front() && x <= coords.back())) return false;
  const auto above = std::upper_bound(coords.begin(), coords.end(), x);
  cell = std::clamp(static_cast<int>(above - coords.begin()) - 1, 0, n - 2);
  const auto c = static_cast<std::size_t>(cell);
  fraction = (x - coords[c]) / (coords[c + 1] - coords[c]);
  return true;
}

std::optional<Vec3> GridField::at(const Vec3& p, double) const {
  glm::ivec3 c;
  Vec3 f;
  for (int a = 0; a < 3; ++a)
    if (!locate(a, p[a], c[a], f[a])) return std::nullopt;
  Vec3 v{0};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::ivec3 o{corner & 1, (corner >> 1) & 1, (corner >> 2) & 1};
    const glm::ivec3 q = c + o;
    const std::size_t index = (static_cast<std::size_t>(q.z) * dims_.y + q.y) * dims_.x + q.x;
    if (!mask_.empty() && !mask_[index]) return std::nullopt;
    const double w = (o.x ? f.x : 1 - f.x) * (o.y ? f.y : 1 - f.y) * (o.z ? f.z : 1 - f.z);
    v += w * values_[index];
  }
  if (!finite(v)) return std::nullopt;
  return v;
}

Vec3 ResolutionChange::smooth(const Vec3& p) {
  // A swirl about z with a drift in +x, so lines cross the plane x = 0, bent by a term
  // nonlinear in x: sampled on a grid, it turns the lines at a rate that jumps at every
  // cell face, by far more on the coarse side (the turning rate itself is curved at x = 0).
  return Vec3{-p.y + 0.6, p.x + 0.35 * std::cos(4 * p.x), 0.2 * std::sin(2 * p.x) + 0.1};
}

namespace {
class SmoothSwirl final : public VectorField {
 public:
  std::optional<Vec3> at(const Vec3& p, double) const override { return ResolutionChange::smooth(p); }
  geom::Bounds domain() const override { return {{-1, -1, -1}, {1, 1, 1}}; }
  std::string name() const override { return "swirl"; }
};
}  // namespace

ResolutionChange::ResolutionChange() {
  const SmoothSwirl swirl;
  coarse_ = std::make_shared<GridField>(GridField::sample(swirl, {{-1, -1, -1}, {0, 1, 1}}, {9, 17, 17}));
  fine_ = std::make_shared<GridField>(GridField::sample(swirl, {{0, -1, -1}, {1, 1, 1}}, {33, 65, 65}));
}

std::optional<Vec3> ResolutionChange::at(const Vec3& p, double t) const {
  return p.x < 0 ? coarse_->at(p, t) : fine_->at(p, t);
}

std::shared_ptr<const VectorField> builtin_field(const std::string& name) {
  if (name == "abc") return std::make_shared<AbcFlow>();
  if (name == "tornado") return std::make_shared<Tornado>();
  if (name == "double-gyre") return std::make_shared<DoubleGyre>();
  if (name == "resolution-change") return std::make_shared<ResolutionChange>();
  return nullptr;
}

std::vector<std::string> builtin_field_names() { return {"abc", "tornado", "double-gyre", "resolution-change"}; }

}  // namespace cs::flow
