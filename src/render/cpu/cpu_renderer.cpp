#include "cpu_renderer.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cs/render/sample_offsets.h>

#include "../analysis_map.h"
#include "curve_pass.h"
#include "embree_meshes.h"
#include "pattern_levels.h"
#include "surface_analysis.h"
#include "volume_pass.h"

namespace cs::render {

namespace {

// The nearest analytic surface's hit (t infinite: none).
Hit analytic_hit(const geom::Scene& scene, const geom::Ray& ray) {
  Hit best;
  for (const auto& s : scene.surfaces)
    if (auto h = s->intersect(ray, 0.0, best.t)) {
      best = Hit{};
      best.t = h->t, best.normal = h->normal, best.surface = s.get();
    }
  return best;
}

// A mesh's hit nearer than the analytic one; `exact`: where set, it takes the exact surface
// normal (where it has one).
Hit mesh_hit(const EmbreeMeshes::MeshHit& h, const geom::Ray& ray, const geom::ExactNormals* exact) {
  Hit best{h.hit.t, h.hit.normal, static_cast<int>(h.mesh), h.triangle, h.u, h.v, nullptr};
  if (exact)
    if (auto n = exact->normal(h.mesh, h.triangle, h.u, h.v, &ray)) best.normal = *n;
  return best;
}

Hit nearest_hit(const geom::Scene& scene, const EmbreeMeshes& meshes, const geom::Ray& ray,
                const geom::ExactNormals* exact) {
  Hit best = analytic_hit(scene, ray);
  if (auto h = meshes.intersect(ray, 0.0, best.t)) best = mesh_hit(*h, ray, exact);
  return best;
}

geom::Vec3 facing(const geom::Vec3& n, const geom::Vec3& to_viewer) { return glm::dot(n, to_viewer) < 0 ? -n : n; }

// The surface analyses at a hit, for its channels.
struct AnalysisValues {
  std::optional<core::Curvature> curvature;
  double draft = NAN;  // radians
};

void write_aovs(Frame& f, std::size_t pixel, const core::ShadingTerms& t, const geom::Vec3& n,
                double depth, const AnalysisValues& a) {
  if (f.aovs.empty()) return;
  float* out = f.aov_data.data() + pixel * f.aovs.size();
  const auto curvature = [&](core::CurvatureQuantity q) { return a.curvature ? core::value(*a.curvature, q) : NAN; };
  using Q = core::CurvatureQuantity;
  for (std::size_t c = 0; c < f.aovs.size(); ++c) {
    double v = 0;
    switch (f.aovs[c]) {
      case Aov::SC: v = t.s_c; break;
      case Aov::SH: v = t.s_h; break;
      case Aov::Fade: v = t.fade; break;
      case Aov::Alpha: v = t.alpha; break;
      case Aov::NdotL: v = t.n_dot_l; break;
      case Aov::NX: v = n.x; break;
      case Aov::NY: v = n.y; break;
      case Aov::NZ: v = n.z; break;
      case Aov::Depth: v = depth; break;
      case Aov::Mask: v = 1; break;
      case Aov::K1: v = curvature(Q::K1); break;
      case Aov::K2: v = curvature(Q::K2); break;
      case Aov::Mean: v = curvature(Q::Mean); break;
      case Aov::Gauss: v = curvature(Q::Gauss); break;
      case Aov::Radius: v = curvature(Q::Radius); break;
      case Aov::ShapeIndex: v = curvature(Q::ShapeIndex); break;
      case Aov::Curvedness: v = curvature(Q::Curvedness); break;
      case Aov::Draft: v = core::degrees(a.draft); break;
      case Aov::Dir1X: v = a.curvature ? a.curvature->d1.x : NAN; break;
      case Aov::Dir1Y: v = a.curvature ? a.curvature->d1.y : NAN; break;
      case Aov::Dir1Z: v = a.curvature ? a.curvature->d1.z : NAN; break;
    }
    out[c] = static_cast<float>(v);
  }
}

}  // namespace

namespace {

// One frame with the scene's BVH and the shading model already built.
// The shading models: the frame's, and one per mesh of its own colour (nullptr: the frame's).
struct Models {
  core::ShadingModel frame;
  std::vector<std::unique_ptr<core::ShadingModel>> own;
  SurfaceAnalysis analysis;  // curvature and draft, with the meshes' tensors where needed
  Models(const geom::Scene& scene, const RenderSettings& s) : frame(pattern_shading(s), s.eval), analysis(scene, s) {
    for (const geom::TriangleMesh& m : scene.meshes)
      own.push_back(m.colour ? std::make_unique<core::ShadingModel>(core::tinted(pattern_shading(s), core::Rgb{*m.colour}), s.eval)
                             : nullptr);
  }
  [[nodiscard]] const core::ShadingModel& of(int mesh) const {
    return mesh >= 0 && own[static_cast<std::size_t>(mesh)] ? *own[static_cast<std::size_t>(mesh)] : frame;
  }
};

Frame render_frame(const geom::Scene& scene, const RenderSettings& s, const EmbreeMeshes& meshes,
                   const Models& models) {
  // The surfaces' view depth per pixel (centre sample), for the curves drawn over them.
  const std::size_t pixels = static_cast<std::size_t>(s.width) * s.height;
  std::vector<float> depth(scene.curves.empty() ? 0 : pixels, INFINITY);
  // Each sample's surface hit, where the volume pass ends its ray (kept, not traced again).
  std::vector<double> surface_t(scene.volumes.empty() ? 0 : pixels * static_cast<std::size_t>(s.spp), INFINITY);
  const core::ShadingModel& model = models.frame;  // the pattern arguments are the same for all
  // The arguments the frame reads: all with AOVs, else those of the pattern's colour.
  const bool all_terms = !s.aovs.empty();
  const auto arguments_at = [&](const core::SurfacePoint& p) {
    return all_terms ? model.arguments(p) : model.colour_arguments(p);
  };
  Frame frame(s.width, s.height, s.aovs);
  const geom::CameraFrame cf = camera_frame(s.camera);
  const geom::PrimaryRays rays_of(s.camera, cf, s.width, s.height);
  const PatternFrame pf = pattern_frame(s);
  std::atomic<int> rows_done{0};
  const geom::ExactNormals* exact = s.exact_normals ? scene.exact_normals.get() : nullptr;
  const SurfaceAnalysis& analysis = models.analysis;
  // A curvature or draft map: each sample's value and light, coloured once the range is known.
  const bool map = s.analysis.kind != core::AnalysisKind::None;
  std::vector<float> map_value(map ? pixels * static_cast<std::size_t>(s.spp) : 0, NAN);
  std::vector<float> map_shade(map_value.size(), 0.0f);  // 0: no analysed surface (the background)

  // The pattern arguments through pixel (x, y) at the sample offset (ox, oy) on the surface
  // `like` was found on: for a mesh, its triangle's plane (as a GPU's helper pixel); else
  // whatever the ray hits.
  const auto arguments_through = [&](int x, int y, double ox, double oy,
                                     const Hit& like) -> std::optional<core::PatternArguments> {
    const geom::Ray ray = rays_of(x + ox, y + oy);
    std::optional<geom::Vec3> n;
    double t = like.t;  // where V is taken when locked: a mesh's neighbour on the triangle's plane
    if (like.mesh >= 0) {
      n = meshes.extrapolated_normal(static_cast<unsigned>(like.mesh), like.triangle, ray, exact, &t);
    } else if (const Hit h = nearest_hit(scene, meshes, ray, exact); std::isfinite(h.t)) {
      n = h.normal, t = h.t;
    }
    if (!n) return std::nullopt;
    const core::Vec3 v = pf.view(ray.origin + t * ray.direction, ray.direction);
    return arguments_at({facing(*n, -ray.direction), pf.light, v, pf.up});
  };
  const bool aa = s.aa && (!map || !s.aovs.empty());
  // One sample's ray, hit and (with anti-aliasing) pattern arguments at a pixel.
  struct Traced {
    geom::Ray ray;
    Hit hit;
    std::optional<core::PatternArguments> arguments;  // nullopt: a miss
  };
  // The rays of up to EmbreeMeshes::kPacket pixels (xs[i], ys[i]) into `out`, the meshes as
  // one Embree packet (a tile of coherent primary rays).
  const auto trace_tile = [&](const int* xs, const int* ys, int count, double ox, double oy, Traced** out) {
    geom::Ray rays[EmbreeMeshes::kPacket];
    double t_max[EmbreeMeshes::kPacket];
    std::optional<EmbreeMeshes::MeshHit> mesh_hits[EmbreeMeshes::kPacket];
    for (int i = 0; i < count; ++i) {
      out[i]->ray = rays[i] = rays_of(xs[i] + ox, ys[i] + oy);
      out[i]->hit = analytic_hit(scene, rays[i]);
      t_max[i] = out[i]->hit.t;
    }
    meshes.intersect_packet(rays, t_max, count, mesh_hits);
    for (int i = 0; i < count; ++i) {
      Traced& tr = *out[i];
      if (mesh_hits[i]) tr.hit = mesh_hit(*mesh_hits[i], tr.ray, exact);
    }
  };

  // The image is drawn in bands of two rows, GL's 2x2 quads (pattern_levels.h), one sample
  // at a time: a pixel's levels take its quad partners' own hits where they give what a GPU's
  // quad would (an analytic surface: whatever the partner's ray hits; a mesh: the partner on
  // the same triangle), and cast the partner's ray again only where not (a mesh's partner on
  // another triangle: extrapolated on this one's plane; a partner outside the band).
  const int bands = (s.height + 1) / 2;
  // Each thread's band buffers, kept for the frame: allocating and zeroing them for each
  // band range anew cost the quad's and the car's Phong frames 12-14% (alternating runs of
  // both builds, 2 threads). Each range is drawn isolated: TBB work waited on inside it (a
  // progress callback's own, or any added later mid-band) cannot run another range on this
  // thread, which would take the same buffers.
  struct BandBuffers {
    std::vector<Traced> traced;
    std::vector<core::Rgb> sums;
  };
  tbb::enumerable_thread_specific<BandBuffers> band_buffers;
  const auto draw_bands = [&](const tbb::blocked_range<int>& band_range) {
    BandBuffers& buffers = band_buffers.local();
    std::vector<Traced>& traced = buffers.traced;  // (lambdas below cannot capture bindings)
    std::vector<core::Rgb>& sums = buffers.sums;
    for (int band = band_range.begin(); band < band_range.end(); ++band) {
      // GL's rows 2 band and 2 band + 1 (counted from the bottom), as image rows (from the top).
      const int rows[2] = {s.height - 1 - 2 * band, s.height - 2 - 2 * band};
      const int row_count = rows[1] >= 0 ? 2 : 1;
      traced.resize(static_cast<std::size_t>(row_count) * s.width);
      sums.assign(traced.size(), core::Rgb{0});
      const auto in_band = [&](int x, int y) -> const Traced* {
        if (x < 0 || x >= s.width) return nullptr;  // a one-pixel-wide image's partner lies off it
        for (int r = 0; r < row_count; ++r)
          if (rows[r] == y) return &traced[static_cast<std::size_t>(r) * s.width + x];
        return nullptr;
      };
      for (int k = 0; k < s.spp; ++k) {
        const std::pair<double, double> offset = sample_offset(k);
        const double ox = offset.first, oy = offset.second;  // (lambdas below cannot capture bindings)
        // Tiles of 8 x 2 pixels (16 x 1 in a band of one row): one packet each.
        const int tile_width = EmbreeMeshes::kPacket / row_count;
        for (int x0 = 0; x0 < s.width; x0 += tile_width) {
          int xs[EmbreeMeshes::kPacket], ys[EmbreeMeshes::kPacket], count = 0;
          Traced* out[EmbreeMeshes::kPacket];
          for (int r = 0; r < row_count; ++r)
            for (int x = x0; x < std::min(x0 + tile_width, s.width); ++x) {
              xs[count] = x, ys[count] = rows[r];
              out[count++] = &traced[static_cast<std::size_t>(r) * s.width + x];
            }
          trace_tile(xs, ys, count, ox, oy, out);
        }
        // With anti-aliasing each hit's pattern arguments, for its own colour and its
        // partners' levels. Taken here, once the band's packets are traced, not in each tile
        // after its packet: the quad's anti-aliased row went from 100 to 80 ms so (2 threads,
        // alternating runs; why the tile loop was slower was not found).
        if (aa)
          for (Traced& tr : traced) {
            tr.arguments.reset();
            if (!std::isfinite(tr.hit.t)) continue;
            const core::Vec3 n = facing(tr.hit.normal, -tr.ray.direction);
            tr.arguments = arguments_at({n, pf.light, pf.view(tr.ray.at(tr.hit.t), tr.ray.direction), pf.up});
          }
        // A partner's arguments as a GPU's quad gives them for a sample on `like`.
        const auto partner = [&](int px, int py, const Hit& like) -> std::optional<core::PatternArguments> {
          if (const Traced* p = in_band(px, py)) {
            if (like.mesh < 0) return p->arguments;  // its own first hit (nullopt: a miss)
            if (p->hit.mesh == like.mesh && p->hit.triangle == like.triangle) return p->arguments;
          }
          return arguments_through(px, py, ox, oy, like);
        };
        for (int r = 0; r < row_count; ++r)
          for (int x = 0; x < s.width; ++x) {
            const int y = rows[r];
            const Traced& tr = traced[static_cast<std::size_t>(r) * s.width + x];
            const geom::Ray& ray = tr.ray;
            const Hit& hit = tr.hit;
            const std::size_t pixel = frame.pixel(x, y);
            core::Rgb& sum = sums[static_cast<std::size_t>(r) * s.width + x];
            if (!surface_t.empty()) surface_t[pixel * static_cast<std::size_t>(s.spp) + k] = hit.t;
            if (k == 0 && !depth.empty() && std::isfinite(hit.t))
              depth[pixel] = static_cast<float>(hit.t * glm::dot(ray.direction, -cf.back));
            if (!std::isfinite(hit.t)) {
              sum += s.background;
              continue;
            }
            const core::Vec3 n = facing(hit.normal, -ray.direction);  // shade the side facing the viewer
            const core::SurfacePoint point{n, pf.light, pf.view(ray.origin + hit.t * ray.direction, ray.direction), pf.up};
            core::Levels levels;
            if (aa) {  // from the quad partners at the same sample offset, as gl's derivatives
              const QuadPartners q = quad_partners(x, y, s.width, s.height);
              auto ax = partner(q.x, y, hit), ay = partner(x, q.y, hit);
              if (!ax) ax = partner(q.other_x, y, hit);
              if (!ay) ay = partner(x, q.other_y, hit);
              levels = pixel_levels(*tr.arguments, ax, ay, s.shading, s.aa_min_spacing_px);
            }
            AnalysisValues values;
            if (analysis.active() && (map || k == 0)) {
              const geom::Vec3 outward = analysis.outward_normal(hit, ray);
              if (analysis.needs_curvature()) values.curvature = analysis.curvature(hit, ray);
              values.draft = analysis.draft(outward);
              if (map) {  // the map's value and light; the shading only for its channels (as gl)
                const std::size_t sample = pixel * static_cast<std::size_t>(s.spp) + k;
                map_value[sample] = static_cast<float>(analysis.map_value(values.curvature, outward));
                map_shade[sample] = static_cast<float>(core::analysis_shade(glm::dot(n, pf.light)));
                if (k == 0 && !s.aovs.empty())
                  write_aovs(frame, pixel, models.of(hit.mesh).shade(point, levels, true), n,
                             hit.t * glm::dot(ray.direction, -cf.back), values);
                continue;
              }
            }
            // With anti-aliasing the arguments are taken already (the same for every model).
            const core::ShadingModel& shading = models.of(hit.mesh);
            core::ShadingTerms t = aa ? shading.shade_at(point, *tr.arguments, levels, all_terms)
                                      : shading.shade(point, levels, all_terms);
            if (glm::dot(n, -ray.direction) < pf.silhouette_threshold) t.colour = s.shading.silhouette.colour;
            sum += t.colour;
            if (k == 0) write_aovs(frame, pixel, t, n, hit.t * glm::dot(ray.direction, -cf.back), values);
          }
      }
      for (int r = 0; r < row_count; ++r)
        for (int x = 0; x < s.width; ++x) {
          const core::Rgb c = sums[static_cast<std::size_t>(r) * s.width + x] / static_cast<double>(s.spp);
          const std::size_t pixel = frame.pixel(x, rows[r]);
          for (int ch = 0; ch < 3; ++ch) frame.rgb[3 * pixel + ch] = static_cast<float>(c[ch]);
        }
      // Each row of the band: a progress callback that throws (a cancelled render) stops it
      // within a band.
      for (int r = 0; r < row_count; ++r) {
        const int done = ++rows_done;
        if (s.progress) s.progress(static_cast<double>(done) / s.height);
      }
    }
  };
  tbb::parallel_for(tbb::blocked_range<int>(0, bands), [&](const tbb::blocked_range<int>& band_range) {
    tbb::this_task_arena::isolate([&] { draw_bands(band_range); });
  });
  if (map) add_map_colours(frame, s, map_value, map_shade);
  // Volumes last, over the surfaces and curves (as GL's volume pass): each sample's ray up to
  // its surface or the nearest curve, over the pixel's colour.
  std::vector<float> curve_depth(scene.volumes.empty() ? 0 : pixels, INFINITY);
  draw_curves(frame, depth, scene, s, model, curve_depth.empty() ? nullptr : &curve_depth);
  if (scene.volumes.empty()) return frame;
  const VolumePass volumes(scene, model, pf);
  tbb::parallel_for(tbb::blocked_range<int>(0, s.height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < s.width; ++x) {
        const std::size_t pixel = frame.pixel(x, y);
        const core::Rgb behind{frame.rgb[3 * pixel], frame.rgb[3 * pixel + 1], frame.rgb[3 * pixel + 2]};
        core::Rgb sum{0};
        for (int k = 0; k < s.spp; ++k) {
          const auto [ox, oy] = sample_offset(k);
          const geom::Ray ray = rays_of(x + ox, y + oy);
          const double t_curve = curve_depth[pixel] / glm::dot(ray.direction, -cf.back);
          const double t_limit = std::min(surface_t[pixel * static_cast<std::size_t>(s.spp) + k], t_curve);
          sum += volumes.composite(ray, t_limit, behind, volume_jitter(x, y, k));
        }
        const core::Rgb c = sum / static_cast<double>(s.spp);
        for (int ch = 0; ch < 3; ++ch) frame.rgb[3 * pixel + ch] = static_cast<float>(c[ch]);
      }
  });
  return frame;
}

}  // namespace

Frame CpuRenderer::render(const geom::Scene& scene, const RenderSettings& s) {
  if (auto e = validate(s); !e.empty()) throw std::runtime_error(e);
  const EmbreeMeshes meshes(scene.meshes, s.flat_normals);
  return render_frame(scene, s, meshes, Models(scene, s));
}

std::vector<double> CpuRenderer::frame_seconds(const geom::Scene& scene, const RenderSettings& settings, int warmup,
                                               int frames) {
  if (auto e = validate(settings); !e.empty()) throw std::runtime_error(e);
  RenderSettings s = settings;
  s.spp = 1;
  s.progress = {};
  const EmbreeMeshes meshes(scene.meshes, s.flat_normals);
  const Models models(scene, s);
  for (int k = 0; k < warmup; ++k) (void)render_frame(scene, s, meshes, models);
  std::vector<double> seconds;
  for (int k = 0; k < frames; ++k) {
    const auto start = std::chrono::steady_clock::now();
    (void)render_frame(scene, s, meshes, models);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return seconds;
}

}  // namespace cs::render
