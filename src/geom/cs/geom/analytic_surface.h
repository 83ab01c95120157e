#pragma once
// A surface whose intersection and normal are computed exactly from its equations, so
// renderings of it carry no tessellation error.
#include <array>
#include <optional>

#include <glm/vec4.hpp>

#include <cs/core/curvature.h>

#include "cs/geom/ray.h"

namespace cs::geom {

// The numbers a shader needs to intersect the surface itself (the GL backend's ray-cast
// impostors); the layout per kind is documented in render/glsl/shaders/surfaces.glsl.
struct ShaderForm {
  enum class Kind { Sphere = 0, Torus = 1, DecayingSinusoid = 2, Blend = 3, StudySphere = 4, IsoVolume = 5 };
  Kind kind = Kind::Sphere;
  std::array<glm::dvec4, 6> params{};
};

class AnalyticSurface {
 public:
  virtual ~AnalyticSurface() = default;
  // The nearest hit with t in (t_min, t_max), or nullopt.
  [[nodiscard]] virtual std::optional<SurfaceHit> intersect(const Ray& ray, double t_min,
                                                            double t_max) const = 0;
  [[nodiscard]] virtual Bounds bounds() const = 0;
  // The principal curvatures at surface point `p` (a hit's), in closed form, signed
  // against the outward normal that intersect() reports; nullopt where the surface has no
  // second derivatives there or does not know them.
  [[nodiscard]] virtual std::optional<core::Curvature> curvature(const Vec3& p) const {
    (void)p;
    return std::nullopt;
  }
  // nullopt for surfaces no shader knows (e.g. a height field of an arbitrary function).
  [[nodiscard]] virtual std::optional<ShaderForm> shader_form() const { return std::nullopt; }
};

}  // namespace cs::geom
