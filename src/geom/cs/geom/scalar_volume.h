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

// How gradients (the shading normals) are taken. Central: differences of the trilinear field
// half a voxel either way, on the fly (no memory). CentralPrecomputed: central differences
// at the samples, stored and interpolated trilinearly (12 bytes a sample, fewer reads a
// gradient). Sobel: the 3x3x3 Sobel operator at the samples, stored likewise (smooths noise
// across the axis it differentiates, for CT and MRI).
enum class GradientFilter { Central, CentralPrecomputed, Sobel };

// The samples as small integers: value = scale * code + offset with code in [0, 2^bits)
// (8 or 16 bits); for GPU textures a quarter or half the size of floats.
struct IntegerCoding {
  double scale = 1, offset = 0;
  int bits = 16;
};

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
  // Gradients by `filter` from now on (Central drops stored ones). Precomputing takes one
  // pass over the samples.
  void set_gradient_filter(GradientFilter filter);
  [[nodiscard]] GradientFilter gradient_filter() const { return filter_; }
  // The stored index-space gradients, one a sample (x fastest); empty for Central.
  [[nodiscard]] const std::vector<glm::vec3>& stored_gradients() const { return gradients_; }
  // The source's value step where the file stored integers scaled by a slope (NIfTI's
  // scl_slope), so integer_coding finds the codes; 0: none known (steps of 1 are tried).
  void set_value_step(double step) { value_step_ = step; }
  [[nodiscard]] double value_step() const { return value_step_; }
  // The world-space box around the grid's eight corners.
  [[nodiscard]] Bounds bounds() const;

 private:
  [[nodiscard]] float sample(int i, int j, int k) const;
  [[nodiscard]] Vec3 stored_gradient(const Vec3& g) const;
  glm::ivec3 dims_;
  std::vector<float> values_;
  glm::dmat4 to_world_, to_index_;
  glm::dmat3 gradient_map_;  // inverse transpose of the linear part
  std::string name_;
  std::pair<float, float> range_;
  GradientFilter filter_ = GradientFilter::Central;
  std::vector<glm::vec3> gradients_;
  double value_step_ = 0;
};

// The samples' integer coding with offset = the smallest value and scale = the value step
// (1 where none is known), when every sample is such a code to within 1e-4 of a step and
// the codes fit 16 bits (8 where they fit 8); nullopt otherwise (store floats).
[[nodiscard]] std::optional<IntegerCoding> integer_coding(const ScalarVolume& v);

[[nodiscard]] std::optional<GradientFilter> parse_gradient_filter(const std::string& name);  // central, central-precomputed, sobel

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
