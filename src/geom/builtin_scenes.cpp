#include "cs/geom/builtin_scenes.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "cs/geom/height_field.h"
#include "cs/geom/iso_surface.h"
#include "cs/geom/sphere.h"
#include "cs/geom/torus.h"

namespace cs::geom {

Bounds Scene::bounds() const {
  Bounds b{Vec3{INFINITY}, Vec3{-INFINITY}};
  for (const auto& s : surfaces) {
    const Bounds sb = s->bounds();
    b.lo = glm::min(b.lo, sb.lo);
    b.hi = glm::max(b.hi, sb.hi);
  }
  for (const auto& m : meshes) {
    const Bounds mb = m.bounds();
    b.lo = glm::min(b.lo, mb.lo);
    b.hi = glm::max(b.hi, mb.hi);
  }
  for (const auto& v : volumes) {
    const Bounds vb = v.volume->bounds();
    b.lo = glm::min(b.lo, vb.lo);
    b.hi = glm::max(b.hi, vb.hi);
  }
  for (const auto& c : curves)
    for (const Vec3& p : c) {
      b.lo = glm::min(b.lo, p);
      b.hi = glm::max(b.hi, p);
    }
  return b;
}

Camera framing_camera(const Bounds& bounds, const Vec3& from, double fov_y) {
  Camera c;
  c.fov_y = fov_y;
  c.target = bounds.centre();
  // The bounding sphere nearly fills the view: its box corners are rarely all in view.
  const double distance = 0.9 * bounds.radius() / std::tan(0.5 * fov_y);
  c.eye = c.target + distance * glm::normalize(from);
  c.up = std::abs(glm::normalize(from).z) > 0.99 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
  c.view_height = 2.2 * bounds.radius();
  return c;
}

Camera model_camera(const Bounds& bounds, const Vec3& up) {
  const bool z_up = std::abs(up.z) > std::abs(up.y);
  Camera c = framing_camera(bounds, z_up ? Vec3{1.2, -1.6, 1.0} : Vec3{1.2, 1.0, 1.6}, core::radians(40));
  c.up = up;
  return c;
}

namespace {

constexpr double kBlendRise = 0.5;       // height of the raised level
constexpr double kBlendHalfWidth = 0.5;  // the blend spans x in [-0.5, 0.5]
constexpr double kBlendSeam = 0.5;       // the two halves merge over y in [-0.5, 0.5]
constexpr double kBlendExtent = 2.0;     // the plane spans [-2, 2]^2

// Quintic smoothstep 6t^5 - 15t^4 + 10t^3 and its derivatives, t in [0, 1].
Profile1D smoothstep5(double t) {
  if (t <= 0) return {0, 0, 0};
  if (t >= 1) return {1, 0, 0};
  return {t * t * t * (t * (6 * t - 15) + 10), 30 * t * t * (t - 1) * (t - 1),
          60 * t * (2 * t - 1) * (t - 1)};
}

HeightSample blend_height(double x, double y) {
  const Profile1D g1 = blend_profile_g1(x), g2 = blend_profile_g2(x);
  // s = 0: G1 half, s = 1: G2 half; a smooth (C2) merge across the seam.
  const Profile1D s = smoothstep5((y + kBlendSeam) / (2 * kBlendSeam));
  const double ds_dy = s.dz / (2 * kBlendSeam), d2s_dy2 = s.d2z / (4 * kBlendSeam * kBlendSeam);
  return {(1 - s.z) * g1.z + s.z * g2.z,   (1 - s.z) * g1.dz + s.z * g2.dz, ds_dy * (g2.z - g1.z),
          (1 - s.z) * g1.d2z + s.z * g2.d2z, ds_dy * (g2.dz - g1.dz),          d2s_dy2 * (g2.z - g1.z)};
}

}  // namespace

Profile1D blend_profile_g1(double x) {
  // Two arcs of radius rho turning by theta each, tangent to the planes and to each other:
  // tan(theta / 2) = rise / width, rho = (width / 2) / sin(theta).
  const double w = 2 * kBlendHalfWidth;
  const double theta = 2 * std::atan(kBlendRise / w);
  const double rho = 0.5 * w / std::sin(theta);
  if (x <= -kBlendHalfWidth) return {0, 0, 0};
  if (x >= kBlendHalfWidth) return {kBlendRise, 0, 0};
  if (x <= 0) {  // concave arc centred at (-w/2, rho)
    const double u = x + kBlendHalfWidth, root = std::sqrt(rho * rho - u * u);
    return {rho - root, u / root, rho * rho / (root * root * root)};
  }
  const double u = x - kBlendHalfWidth, root = std::sqrt(rho * rho - u * u);  // convex arc
  return {kBlendRise - rho + root, -u / root, -rho * rho / (root * root * root)};
}

Profile1D blend_profile_g2(double x) {
  const double w = 2 * kBlendHalfWidth;
  const Profile1D s = smoothstep5((x + kBlendHalfWidth) / w);
  return {kBlendRise * s.z, kBlendRise * s.dz / w, kBlendRise * s.d2z / (w * w)};
}

namespace {
constexpr double kSinusoidAmplitude = 0.2, kSinusoidOmega = 3.0, kSinusoidSigma = 1.5;
}  // namespace

HeightSample decaying_sinusoid(double x, double y) {
  constexpr double a = kSinusoidAmplitude, omega = kSinusoidOmega, sigma = kSinusoidSigma;
  const double e = std::exp(-(x * x + y * y) / (2 * sigma * sigma));
  const double sx = std::sin(omega * x), sy = std::sin(omega * y);
  const double cx = std::cos(omega * x), cy = std::cos(omega * y);
  const double h = a * sx * sy * e;
  // e's derivatives over e: e_x = -x / sigma^2, e_xx = x^2 / sigma^4 - 1 / sigma^2, e_xy = x y / sigma^4.
  const double s2 = sigma * sigma, ex = -x / s2, ey = -y / s2;
  const double exx = x * x / (s2 * s2) - 1 / s2, eyy = y * y / (s2 * s2) - 1 / s2, exy = x * y / (s2 * s2);
  return {h,
          a * e * (omega * cx * sy) - h * x / s2,
          a * e * (omega * sx * cy) - h * y / s2,
          a * e * (-omega * omega * sx * sy + 2 * omega * cx * sy * ex + sx * sy * exx),
          a * e * (omega * omega * cx * cy + omega * cx * sy * ey + omega * sx * cy * ex + sx * sy * exy),
          a * e * (-omega * omega * sx * sy + 2 * omega * sx * cy * ey + sx * sy * eyy)};
}

std::vector<std::string> builtin_scene_names() {
  return {"sphere", "torus", "heightfield", "study", "blend"};
}

std::optional<Scene> builtin_scene(const std::string& name, const SceneOptions& options) {
  Scene s;
  s.name = name;
  const double fov = core::radians(40);
  if (name == "sphere") {
    s.surfaces.push_back(std::make_shared<Sphere>());
    s.camera.eye = Vec3{0, 0, 3.5};  // the sphere fills 80% of the height
    s.camera.fov_y = fov;
  } else if (name == "torus") {
    s.surfaces.push_back(std::make_shared<Torus>(1.0, 0.4));
    s.camera = framing_camera(s.bounds(), Vec3{0, -1.2, 1}, fov);
    s.camera.eye = Vec3{0, -3.0, 2.6};  // closer than the bounding sphere asks: the torus is flat
  } else if (name == "heightfield") {
    constexpr double e = 3.0;
    const double slope = sampled_max_slope(decaying_sinusoid, -e, e, -e, e);
    auto hf = std::make_shared<HeightField>(decaying_sinusoid, -e, e, -e, e, -0.21, 0.21, slope);
    ShaderForm form;
    form.kind = ShaderForm::Kind::DecayingSinusoid;
    form.params[1] = glm::dvec4(kSinusoidAmplitude, kSinusoidOmega, kSinusoidSigma, 0);
    hf->set_shader_form(form);
    s.surfaces.push_back(hf);
    s.camera = framing_camera(s.bounds(), Vec3{0, -1.4, 1}, fov);
    s.camera.eye = Vec3{0, -6.0, 4.4};
  } else if (name == "study") {
    s.surfaces.push_back(std::make_shared<StudySphere>(options.study));
    // The sphere fills most of the screen.
    s.camera.eye = Vec3{0, 0, 3.2};
    s.camera.fov_y = fov;
  } else if (name == "blend") {
    constexpr double e = kBlendExtent;
    const double slope = sampled_max_slope(blend_height, -e, e, -e, e);
    auto hf = std::make_shared<HeightField>(blend_height, -e, e, -e, e, -0.01, kBlendRise + 0.01, slope);
    ShaderForm form;
    form.kind = ShaderForm::Kind::Blend;
    form.params[1] = glm::dvec4(kBlendRise, kBlendHalfWidth, kBlendSeam, 0);
    hf->set_shader_form(form);
    s.surfaces.push_back(hf);
    s.camera.target = Vec3{0, 0, 0.2};
    // From the G1 half (front) along the step, so the G2 half lies behind it.
    s.camera.eye = Vec3{-2.2, -2.6, 2.4};
    s.camera.up = Vec3{0, 0, 1};
    s.camera.fov_y = core::radians(35);
  } else if (auto volume = analytic_volume(name, options.volume_samples)) {
    // The isosurface of a sampled analytic volume.
    const double iso = options.iso ? *options.iso : default_iso(name);
    volume->set_gradient_filter(options.gradient);
    s.surfaces.push_back(std::make_shared<IsoSurface>(std::make_shared<ScalarVolume>(std::move(*volume)), iso));
    s.camera = framing_camera(s.bounds(), Vec3{0.8, -1.4, 1.0}, fov);
    s.camera.up = Vec3{0, 0, 1};
  } else {
    return std::nullopt;
  }
  return s;
}

}  // namespace cs::geom
