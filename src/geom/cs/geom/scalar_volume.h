#pragma once
// A scalar volume (CT, MRI, simulation output, or an analytic signal sampled on a grid):
// samples on an index grid and the affine map from index to world space (voxel size and
// orientation, as NIfTI's sform/qform gives it), trilinearly interpolated.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/ext/matrix_double4x4.hpp>
#include <glm/vec3.hpp>

#include "cs/geom/ray.h"

namespace cs::geom {

class ScalarVolume {
 public:
  // dims: samples per axis (each >= 2); values: x fastest; index_to_world: affine (world =
  // M (i, j, k, 1)), invertible. Throws std::invalid_argument otherwise.
  ScalarVolume(const glm::ivec3& dims, std::vector<float> values, const glm::dmat4& index_to_world, std::string name);

  [[nodiscard]] const glm::ivec3& dims() const { return dims_; }
  [[nodiscard]] const std::vector<float>& values() const { return values_; }
  [[nodiscard]] const glm::dmat4& index_to_world() const { return to_world_; }
  [[nodiscard]] const glm::dmat4& world_to_index() const { return to_index_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] std::pair<float, float> range() const { return range_; }

  // Trilinear at a point in index coordinates; nullopt outside [0, dims - 1].
  [[nodiscard]] std::optional<double> at_index(const Vec3& g) const;
  // The world-space gradient at a point in index coordinates (central differences of the
  // trilinear field, half a voxel either way, mapped through the inverse transpose).
  [[nodiscard]] Vec3 gradient_at_index(const Vec3& g) const;
  // The same gradient in index space (value per voxel along each index axis).
  [[nodiscard]] Vec3 index_gradient(const Vec3& g) const;
  // The world-space box around the grid's eight corners.
  [[nodiscard]] Bounds bounds() const;

 private:
  [[nodiscard]] float sample(int i, int j, int k) const;
  glm::ivec3 dims_;
  std::vector<float> values_;
  glm::dmat4 to_world_, to_index_;
  glm::dmat3 gradient_map_;  // inverse transpose of the linear part
  std::string name_;
  std::pair<float, float> range_;
};

// Analytic volumes sampled on n^3 points (the `--scene` names): "marschner-lobb" (the
// Marschner-Lobb test signal, f_M = 6, alpha = 0.25, on [-1, 1]^3; iso 0.5 is its classic
// surface), "sphere-sdf" (signed distance to the unit sphere on [-1.5, 1.5]^3) and
// "torus-sdf" (to the torus R = 1, r = 0.4 about z, on [-1.5, 1.5]^2 x [-0.6, 0.6]).
// nullopt for another name.
[[nodiscard]] std::optional<ScalarVolume> analytic_volume(const std::string& name, int n);
[[nodiscard]] std::vector<std::string> analytic_volume_names();
// The closed forms, for tests and iso defaults.
[[nodiscard]] double marschner_lobb(const Vec3& p);
// The iso value that shows each analytic volume's surface (0.5, 0, 0).
[[nodiscard]] double default_iso(const std::string& name);

}  // namespace cs::geom
