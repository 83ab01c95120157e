#include "curve_pass.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cs/geom/polyline_tangents.h>

#include "segment_pixels.h"

namespace cs::render {
namespace {

// The nearest ribbon fragment of a pixel.
struct Fragment {
  float rank = INFINITY;  // the depth that decides visibility (see tube_depth)
  float depth = INFINITY;
  float coverage = 0;
  bool halo = false;  // a halo: background colour, no AOVs
  std::size_t curve = SIZE_MAX, segment = 0;  // whose fragment it is
  core::ShadingTerms terms;
  core::Vec3 tangent{0};
};

// Ribbons are ranked in depth as tubes would be: a fragment `offset` pixels off the centre
// line lies deeper by the tube's cross-section, so where segments overlap (a curve seen
// end-on, the joints) the one whose centre line passes nearest the pixel shows. The GL
// backend writes the same depth (curve.frag).
// The size of a pixel at `depth` in world units.
double pixel_size(double depth, const geom::Camera& c, int height) {
  return c.projection == geom::Projection::Orthographic ? c.view_height / height : depth * 2 * std::tan(0.5 * c.fov_y) / height;
}

double tube_depth(double depth, double offset_px, double half_px, const geom::Camera& c, int height) {
  const double q = std::min(1.0, offset_px / half_px);
  return depth + half_px * pixel_size(depth, c, height) * (1 - std::sqrt(1 - q * q));
}

struct SegmentEnd {
  core::Vec3 point, tangent;
  geom::ImagePoint image;
};

// Anti-aliasing levels of a segment (spec section 4): the rate of the pattern arguments per
// pixel along its image, from their values at the two ends (curve.frag does the same).
core::Levels segment_levels(const core::ShadingModel& model, const RenderSettings& s, const geom::CameraFrame& cf,
                            const PatternFrame& pf, const SegmentEnd& a, const SegmentEnd& b) {
  const auto arguments = [&](const SegmentEnd& e) {
    const core::Vec3 dir = s.camera.projection == geom::Projection::Orthographic ? -cf.back : glm::normalize(e.point - s.camera.eye);
    return model.curve_arguments({e.tangent, pf.light, pf.view(e.point, dir), pf.up});
  };
  const core::PatternArguments pa = arguments(a), pb = arguments(b);
  const double pixels = std::max(std::hypot(b.image.x - a.image.x, b.image.y - a.image.y), 1e-6);
  core::Levels l;
  l.cycle = core::level_from_rate(s.shading.cycle.g, std::abs(pb.cycle - pa.cycle) / pixels, s.aa_min_spacing_px);
  if (pa.hatch_defined && pb.hatch_defined)
    l.hatch = core::level_from_rate(s.shading.hatch.g, std::abs(pb.hatch - pa.hatch) / pixels, s.aa_min_spacing_px);
  return l;
}

}  // namespace

void draw_curves(Frame& frame, const std::vector<float>& surface_depth, const geom::Scene& scene,
                 const RenderSettings& s, const core::ShadingModel& model, std::vector<float>* curve_depth) {
  if (scene.curves.empty()) return;
  const geom::CameraFrame cf = geom::camera_frame(s.camera);
  const PatternFrame pf = pattern_frame(s);
  const double half = 0.5 * s.curve_width_px;
  const double halo = s.curve_halo_px;
  const double halo_gap = halo > 0 ? curve_halo_gap(s, scene) : 0.0;
  const bool coloured = scene.curve_colours.size() == scene.curves.size();
  std::vector<Fragment> nearest(static_cast<std::size_t>(frame.width) * frame.height);

  // Bands of rows in parallel: each owns its pixels, so no two threads touch one; every
  // band walks all segments and keeps what falls in its rows.
  // Tangents and image positions once, for all bands.
  std::vector<std::vector<core::Vec3>> tangents_of;
  std::vector<std::vector<std::optional<geom::ImagePoint>>> image_of;
  std::vector<std::vector<core::Levels>> levels_of;  // per segment, with anti-aliasing on
  for (const auto& c : scene.curves) {
    tangents_of.push_back(geom::polyline_tangents(c));
    auto& im = image_of.emplace_back();
    for (const core::Vec3& p : c) im.push_back(geom::project_to_image(s.camera, cf, frame.width, frame.height, p));
    auto& lv = levels_of.emplace_back(c.size() > 1 ? c.size() - 1 : 0);
    if (!s.aa) continue;
    for (std::size_t i = 0; i + 1 < c.size(); ++i)
      if (im[i] && im[i + 1])
        lv[i] = segment_levels(model, s, cf, pf, {c[i], tangents_of.back()[i], *im[i]},
                               {c[i + 1], tangents_of.back()[i + 1], *im[i + 1]});
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, frame.height, 16), [&](const tbb::blocked_range<int>& rows) {
    for (std::size_t ci = 0; ci < scene.curves.size(); ++ci) {
      const auto& curve = scene.curves[ci];
      if (curve.size() < 2) continue;
      const std::vector<core::Vec3>& tangents = tangents_of[ci];
      const bool tinted = coloured && scene.curve_colours[ci].size() == curve.size();
      for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
        const auto& a = image_of[ci][i];
        const auto& b = image_of[ci][i + 1];
        if (!a || !b) continue;
        for_each_pixel_near(*a, *b, half + halo + 0.5, frame.width, rows.begin(), rows.end(),
                            [&](int x, int y, double u, double offset) {
          // Depth and point along the segment (linear in the image is near enough inside a pixel).
          const double depth = a->depth + u * (b->depth - a->depth);
          const double bias = s.curve_depth_bias_px * pixel_size(depth, s.camera, frame.height);
          const std::size_t p = frame.pixel(x, y);
          if (offset > half + 0.5) {  // the halo: hides what lies more than the gap behind
            const double rank = depth + halo_gap - bias;
            if (rank > surface_depth[p] || rank >= nearest[p].rank) return;
            Fragment& f = nearest[p];
            f.rank = static_cast<float>(rank);
            f.depth = static_cast<float>(depth);
            f.coverage = static_cast<float>(std::clamp(half + halo + 0.5 - offset, 0.0, 1.0));
            f.halo = true;
            f.curve = ci;
            f.segment = i;
            return;
          }
          double coverage = std::clamp(half + 0.5 - offset, 0.0, 1.0);
          const double rank = tube_depth(depth, offset, half, s.camera, frame.height) - bias;
          if (rank > surface_depth[p]) return;
          // At a joint two segments of one curve cover the pixel together (GL blends both):
          // the pixel keeps the larger coverage, whichever segment is nearer.
          Fragment& f = nearest[p];
          const bool joint = !f.halo && f.curve == ci && (f.segment + 1 == i || i + 1 == f.segment);
          if (rank >= f.rank) {
            if (joint) f.coverage = std::max(f.coverage, static_cast<float>(coverage));
            return;
          }
          if (joint) coverage = std::max(coverage, static_cast<double>(f.coverage));
          const core::Vec3 point = curve[i] + u * (curve[i + 1] - curve[i]);
          core::Vec3 tangent = (1 - u) * tangents[i] + u * tangents[i + 1];
          const double tl = glm::length(tangent);
          if (!(tl > 0)) return;
          tangent /= tl;
          const core::Vec3 dir = s.camera.projection == geom::Projection::Orthographic
                                     ? -cf.back
                                     : glm::normalize(point - s.camera.eye);
          f.rank = static_cast<float>(rank);
          f.depth = static_cast<float>(depth);
          f.coverage = static_cast<float>(coverage);
          f.halo = false;
          f.curve = ci;
          f.segment = i;
          f.tangent = tangent;
          const core::Rgb tint =
              tinted ? (1 - u) * scene.curve_colours[ci][i] + u * scene.curve_colours[ci][i + 1] : core::Rgb{1.0};
          f.terms = model.shade_curve({tangent, pf.light, pf.view(point, dir), pf.up}, levels_of[ci][i], !frame.aovs.empty(), tint);
        });
      }
    }
  });
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const std::size_t p = frame.pixel(x, y);
      const Fragment& f = nearest[p];
      if (f.coverage <= 0) continue;
      if (curve_depth) (*curve_depth)[p] = f.rank;
      const core::Rgb colour = f.halo ? s.background : f.terms.colour;
      for (int ch = 0; ch < 3; ++ch) {
        float& v = frame.rgb[3 * p + ch];
        v = static_cast<float>(v + f.coverage * (colour[ch] - v));
      }
      if (frame.aovs.empty() || f.coverage < 0.5f || f.halo) continue;
      float* out = frame.aov_data.data() + p * frame.aovs.size();
      for (std::size_t c = 0; c < frame.aovs.size(); ++c) {
        double v = 0;
        switch (frame.aovs[c]) {
          case Aov::SC: v = f.terms.s_c; break;
          case Aov::SH: v = f.terms.s_h; break;
          case Aov::Fade: v = f.terms.fade; break;
          case Aov::Alpha: v = f.terms.alpha; break;
          case Aov::NdotL: v = f.terms.n_dot_l; break;
          case Aov::NX: v = f.tangent.x; break;
          case Aov::NY: v = f.tangent.y; break;
          case Aov::NZ: v = f.tangent.z; break;
          case Aov::Depth: v = f.depth; break;
          case Aov::Mask: v = 1; break;
          default: v = NAN; break;  // the surface analyses: a curve has no surface curvature
        }
        out[c] = static_cast<float>(v);
      }
    }
}

}  // namespace cs::render
