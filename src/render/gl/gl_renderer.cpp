#include "gl_renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <tuple>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include <cs/core/mapping_table.h>
#include <cs/core/presets.h>
#include <cs/geom/iso_surface.h>
#include <cs/geom/polyline_tangents.h>

#include <cs/render/sample_offsets.h>

#include "../analysis_map.h"
#include "gl_context.h"
#include "frame_targets.h"
#include "frame_texture.h"
#include "gl_program.h"
#include "gpu_params.h"
#include "program_cache.h"
#include "scene_buffers.h"

namespace cs::render::gl {
namespace {

// colour+mask, terms, normal, depth, and the analyses' (allocated only for them; see outputs.glsl)
constexpr int kAttachments = FrameTargets::kMaxAttachments;
constexpr int kAnalysisAttachment = 4;
// Frame attachments up to this size stay for the next frame (the viewer's: 1400x1050 with
// every attachment is 118 MB).
constexpr double kKeptTargetBytes = 256.0 * 1024 * 1024;

// Whether the analyses' channels are drawn: a curvature or draft map, or their AOVs.
bool wants_analysis(const RenderSettings& s) {
  return s.analysis.kind != core::AnalysisKind::None || std::any_of(s.aovs.begin(), s.aovs.end(), is_analysis);
}

// The program variant that draws `s`: its pattern, base, evaluation, ... (see shading.glsl),
// the camera's projection and the patterns' lock; meshes then choose their normals' kind.
ShaderVariant variant_of(const RenderSettings& s) {
  const bool aa = s.aa && s.aa_min_spacing_px > 0;
  const bool locked_silhouettes = s.pattern_camera && s.shading.silhouette.enabled;
  ShaderVariant v = shader_variant(pattern_shading(s), s.eval == core::Eval::Lut, aa, locked_silhouettes,
                                   !s.aovs.empty(), wants_analysis(s));
  v.orthographic = s.camera.projection == geom::Projection::Orthographic;
  v.pattern_lock = static_cast<GpuPatternLock>(pattern_frame(s).lock);  // gpu_params.cpp checks the values agree
  return v;
}

// A mesh's variant: flat normals where asked, or where the mesh has none of its own.
ShaderVariant mesh_variant(ShaderVariant v, const RenderSettings& s, bool has_normals) {
  v.flat_normals = s.flat_normals || !has_normals;
  return v;
}

// Row 0 the 1D table, then the rows of the 2D table (as mapping.glsl's lookup expects).
GLuint make_lut(const core::MappingFunction& g, int max_width) {
  const int n = std::min(core::recommended_samples(g), max_width);
  const core::MappingTable1D t1(g, n);
  const core::MappingTable2D t2(g, n, core::kTableRowsPerLevel);
  std::vector<float> data;
  data.reserve(static_cast<std::size_t>(n) * (1 + t2.rows()) * 4);
  const auto append = [&](const core::MappingTexel& t) { data.insert(data.end(), {t.sum, t.r, t.g, t.b}); };
  for (const auto& t : t1.texels()) append(t);
  for (const auto& t : t2.texels()) append(t);
  return make_texture(n, 1 + t2.rows(), data.data(), true);
}

// g_c's weights (row 0) and colours (row 1), g_h's in rows 2 and 3.
GLuint make_lists(const core::ShadingParams& p) {
  const std::size_t width = std::max<std::size_t>(
      {1, p.cycle.g.weights.size(), p.cycle.g.colours.size(), p.hatch.g.weights.size(), p.hatch.g.colours.size()});
  std::vector<float> data(width * 4 * 4, 0.0f);
  const auto put = [&](int row, std::size_t i, float r, float g, float b) {
    float* t = &data[(row * width + i) * 4];
    t[0] = r, t[1] = g, t[2] = b;
  };
  int row = 0;
  for (const core::MappingFunction* g : {&p.cycle.g, &p.hatch.g}) {
    for (std::size_t i = 0; i < g->weights.size(); ++i) put(row, i, static_cast<float>(g->weights[i]), 0, 0);
    for (std::size_t i = 0; i < g->colours.size(); ++i)
      put(row + 1, i, static_cast<float>(g->colours[i].r), static_cast<float>(g->colours[i].g),
          static_cast<float>(g->colours[i].b));
    row += 2;
  }
  return make_texture(static_cast<int>(width), 4, data.data(), false);
}

// The scene's extent along the view axis, for the depth buffer.
std::pair<double, double> depth_range(const geom::Bounds& b, const geom::Camera& c, const geom::CameraFrame& f) {
  double lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k < 8; ++k) {
    const core::Vec3 corner{k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z};
    const double z = glm::dot(corner - c.eye, -f.back);
    lo = std::min(lo, z), hi = std::max(hi, z);
  }
  const double margin = 0.01 * (hi - lo) + 1e-3;
  return {std::max(lo - margin, 1e-4), hi + margin};
}

glm::mat4 view_projection(const geom::Camera& c, const geom::CameraFrame& f, int width, int height, double sx,
                          double sy, double near, double far) {
  const glm::dmat4 view = glm::lookAt(c.eye, c.eye - f.back, f.up);
  const double aspect = static_cast<double>(width) / height;
  glm::dmat4 proj;
  if (c.projection == geom::Projection::Orthographic) {
    const double h = 0.5 * c.view_height;
    proj = glm::ortho(-h * aspect, h * aspect, -h, h, near, far);
  } else {
    proj = glm::perspective(c.fov_y, aspect, near, far);
  }
  // Sub-pixel jitter for supersampling, as the CPU renderer's sample offsets.
  const glm::dmat4 jitter = glm::translate(glm::dmat4(1.0), {2.0 * (sx - 0.5) / width, 2.0 * (0.5 - sy) / height, 0.0});
  return glm::mat4(jitter * proj * view);
}

// Uses `p` with the shading tables on units 0 to 2 (as shading.glsl expects).
void bind_samplers(const GlProgram& p) {
  glUseProgram(p.id());
  glUniform1i(p.uniform("lists"), 0);
  glUniform1i(p.uniform("cycle_lut"), 1);
  glUniform1i(p.uniform("hatch_lut"), 2);
}

void bind_volume_samplers(const GlProgram& p) {
  glUniform1i(p.uniform("volume_samples"), 3);
  glUniform1i(p.uniform("volume_gradients"), 5);
  glUniform1i(p.uniform("volume_bricks"), 8);
}

// What of the settings makes a frame's look (and chooses its shader variant with the AOVs
// and analyses, which render_to_texture does not draw): the shading, the projection, the
// patterns' lock and the normals' kind; the camera's place stays the frame's own.
struct Look {
  core::ShadingParams shading;
  core::Eval eval;
  bool aa;
  double aa_min_spacing_px;
  geom::Projection projection;
  std::optional<geom::Camera> pattern_camera;
  bool flat_normals;
  explicit Look(const RenderSettings& s)
      : shading(s.shading),
        eval(s.eval),
        aa(s.aa),
        aa_min_spacing_px(s.aa_min_spacing_px),
        projection(s.camera.projection),
        pattern_camera(s.pattern_camera),
        flat_normals(s.flat_normals) {}
  [[nodiscard]] RenderSettings applied_to(RenderSettings s) const {
    s.shading = shading, s.eval = eval, s.aa = aa, s.aa_min_spacing_px = aa_min_spacing_px;
    s.camera.projection = projection, s.pattern_camera = pattern_camera, s.flat_normals = flat_normals;
    return s;
  }
};

// The programs that drawing `scene` with `s` uses: each kind's, a mesh's by its normals.
std::vector<std::pair<ShaderVariant, ProgramKind>> programs_drawn(const geom::Scene& scene, const RenderSettings& s) {
  const ShaderVariant v = variant_of(s);
  std::vector<std::pair<ShaderVariant, ProgramKind>> programs;
  if (!scene.surfaces.empty()) programs.emplace_back(v, ProgramKind::Raycast);
  for (const bool has_normals : {true, false}) {
    const auto has = [&](const geom::TriangleMesh& m) { return m.normals.empty() != has_normals; };
    if (std::any_of(scene.meshes.begin(), scene.meshes.end(), has))
      programs.emplace_back(mesh_variant(v, s, has_normals), ProgramKind::Mesh);
  }
  if (!scene.curves.empty()) programs.emplace_back(v, ProgramKind::Curve);
  if (!scene.volumes.empty()) programs.emplace_back(v, ProgramKind::Volume);
  return programs;
}

}  // namespace

// The programs by variant (compiled when first drawn) and what stays between frames.
struct GlRenderer::State {
  ProgramCache programs;
  FrameTargets targets;  // the last frame's attachments, kept while size and kind stay
  std::unique_ptr<GlProgram> resolve;  // render_to_texture's (resolve.frag), made when first used
  GLuint empty_vao = 0;
  const geom::Scene* kept_scene = nullptr;  // keep_uploaded's scene and, once drawn, its buffers
  std::unique_ptr<SceneBuffers> kept;
  std::size_t uploads = 0;
  std::optional<Look> last_look;  // of the last frame render_to_texture drew in its own look
  State() {
    // Compile on the driver's threads where it can (a new variant then need not stall a frame).
    if (epoxy_has_gl_extension("GL_KHR_parallel_shader_compile")) glMaxShaderCompilerThreadsKHR(0xFFFFFFFFu);
    // One program at start-up, so that a driver that cannot compile our shaders fails here
    // (make_renderer("auto") then falls back to the cpu), not at the first frame.
    (void)programs.get(shader_variant(*core::preset("default"), false, true, false, true, false), ProgramKind::Mesh);
    glCreateVertexArrays(1, &empty_vao);
  }
  ~State() { glDeleteVertexArrays(1, &empty_vao); }
};

GlRenderer::GlRenderer() : owned_(create_headless_context()), context_(owned_.get()) {
  state_ = std::make_unique<State>();
}

GlRenderer::GlRenderer(GlContext& context) : context_(&context) {
  context_->make_current();
  state_ = std::make_unique<State>();
}

std::size_t GlRenderer::programs_built() const { return state_->programs.built(); }

void GlRenderer::keep_uploaded(const geom::Scene* scene) {
  context_->make_current();
  state_->kept.reset();
  state_->kept_scene = scene;
}

std::size_t GlRenderer::scene_uploads() const { return state_->uploads; }

GlRenderer::~GlRenderer() {
  if (context_) context_->make_current();
  state_.reset();
}

std::string GlRenderer::device() const { return context_->renderer(); }

// Everything one frame needs on the GPU, made once per render() or benchmark() call:
// parameters, tables, attachments and the scene's meshes (uploaded once, drawn as often
// as asked).
class GlRenderer::Prepared {
 public:
  // `display`: the frame is shown, not read back (render_to_texture, and what frame_seconds
  // times without AOVs): its colour attachment has the window's 8 bits, not 32-bit floats.
  Prepared(State& state, const geom::Scene& scene, const RenderSettings& s, bool display = false)
      : programs_(state.programs),
        variant_(variant_of(s)),
        empty_vao_(state.empty_vao),
        s_(s),
        analysis_(wants_analysis(s)) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (s.width > max_size || s.height > max_size)
      throw std::runtime_error("image size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                               " exceeds the GL limit of " + std::to_string(max_size) + " (use --backend cpu)");
    if (state.kept_scene == &scene) {  // kept between frames (keep_uploaded)
      if (!state.kept) state.kept = std::make_unique<SceneBuffers>(scene), ++state.uploads;
      buffers_ = state.kept.get();
    } else {
      own_ = std::make_unique<SceneBuffers>(scene), ++state.uploads;
      buffers_ = own_.get();
    }
    if (analysis_) buffers_->add_curvature(scene);
    cf_ = camera_frame(s.camera);
    pattern_ = pattern_frame(s);
    std::tie(near_, far_) = depth_range(buffers_->bounds, s.camera, cf_);
    const bool lut = s.eval == core::Eval::Lut;

    glCreateBuffers(2, ubo_);
    const GpuShadingParams shading = pack_shading(pattern_shading(s), lut);
    glNamedBufferStorage(ubo_[0], sizeof shading, &shading, 0);
    glNamedBufferStorage(ubo_[1], sizeof(GpuFrameParams), nullptr, GL_DYNAMIC_STORAGE_BIT);
    const std::vector<float> none(4, 0.0f);
    textures_[0] = make_lists(s.shading);
    textures_[1] = lut ? make_lut(s.shading.cycle.g, max_size) : make_texture(1, 1, none.data(), false);
    textures_[2] = lut ? make_lut(s.shading.hatch.g, max_size) : make_texture(1, 1, none.data(), false);

    // Only the attachments that are written: without AOVs that is the colour alone (each
    // RGBA32F target of 1400x1100 is 25 MB of host memory on llvmpipe, cleared every frame).
    attachments_ = analysis_ ? kAttachments : s.aovs.empty() ? 1 : kAnalysisAttachment;
    state.targets.ensure(s.width, s.height, attachments_, !buffers_->volumes.empty(), display);
    // Kept for the next frame unless big (a poster-sized render need not hold its memory).
    if (static_cast<double>(s.width) * s.height * 16.0 * attachments_ > kKeptTargetBytes) release_targets_ = &state.targets;
    fbo_ = state.targets.fbo();
    for (int i = 0; i < attachments_; ++i) targets_[i] = state.targets.colour(i);
    depth_copy_ = state.targets.depth_copy(), depth_fbo_ = state.targets.depth_copy_fbo();
    if (!scene.curves.empty()) halo_gap_ = curve_halo_gap(s_, scene);
    for (const auto& m : scene.meshes) {
      GLuint own = 0;
      if (m.colour) {  // an object of its own colour draws with its own parameter block
        const GpuShadingParams tinted = pack_shading(core::tinted(pattern_shading(s), core::Rgb{*m.colour}), lut);
        glCreateBuffers(1, &own);
        glNamedBufferStorage(own, sizeof tinted, &tinted, 0);
      }
      mesh_shading_.push_back(own);
    }
  }

  ~Prepared() {
    glDeleteBuffers(static_cast<GLsizei>(mesh_shading_.size()), mesh_shading_.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteTextures(3, textures_);
    if (release_targets_) release_targets_->release();
    glDeleteBuffers(2, ubo_);
  }
  Prepared(const Prepared&) = delete;
  Prepared& operator=(const Prepared&) = delete;

  // Draws sample k (sample_offset(k) within each pixel) into the attachments.
  void draw(int k) {
    draw_surfaces(k);
    draw_overlays(k);
  }

  // The surfaces of sample k (analytic, then meshes), on cleared attachments.
  void draw_surfaces(int k) {
    const auto [ox, oy] = sample_offset(k);
    const GpuFrameParams fp = pack_frame(s_.camera, cf_, pattern_, s_.width, s_.height, ox, oy, near_, far_,
                                         s_.aa ? s_.aa_min_spacing_px : 0.0);
    glNamedBufferSubData(ubo_[1], 0, sizeof fp, &fp);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo_[0]);
    glBindBufferBase(GL_UNIFORM_BUFFER, 1, ubo_[1]);
    for (int unit = 0; unit < 3; ++unit) glBindTextureUnit(static_cast<GLuint>(unit), textures_[unit]);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, s_.width, s_.height);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_DITHER);  // on by default: a driver may dither the 8-bit colour of shown frames
    const float background[4] = {static_cast<float>(s_.background.r), static_cast<float>(s_.background.g),
                                 static_cast<float>(s_.background.b), 0.0f};
    const float zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(fbo_, GL_COLOR, 0, background);
    for (int i = 1; i < attachments_; ++i) glClearNamedFramebufferfv(fbo_, GL_COLOR, i, zero);
    glClearNamedFramebufferfi(fbo_, GL_DEPTH_STENCIL, 0, 1.0f, 0);

    const glm::mat4 vp = view_projection(s_.camera, cf_, s_.width, s_.height, ox, oy, near_, far_);
    if (!buffers_->forms.empty()) {
      const GlProgram& raycast = program(ProgramKind::Raycast);
      bind_samplers(raycast);
      glUniformMatrix4fv(raycast.uniform("view_projection"), 1, GL_FALSE, &vp[0][0]);
      set_pull(raycast);
      glBindVertexArray(empty_vao_);
      bind_volume_samplers(raycast);
      for (std::size_t fi = 0; fi < buffers_->forms.size(); ++fi) {
        const geom::ShaderForm& f = buffers_->forms[fi];
        bind_volume(raycast, buffers_->surface_volumes[fi]);
        glUniform1i(raycast.uniform("surface_kind"), static_cast<int>(f.kind));
        float params[24];
        for (int i = 0; i < 6; ++i)
          for (int c = 0; c < 4; ++c) params[4 * i + c] = static_cast<float>(f.params[i][c]);
        glUniform4fv(raycast.uniform("surface_params"), 6, params);
        glDrawArrays(GL_TRIANGLES, 0, 3);
      }
    }
    const GlProgram* bound = nullptr;
    for (std::size_t mi = 0; mi < buffers_->meshes.size(); ++mi) {
      const MeshBuffers& b = buffers_->meshes[mi];
      const GlProgram& mesh = programs_.get(mesh_variant(variant_, s_, b.has_normals), ProgramKind::Mesh);
      if (&mesh != bound) {
        bound = &mesh;
        bind_samplers(mesh);
        glUniformMatrix4fv(mesh.uniform("view_projection"), 1, GL_FALSE, &vp[0][0]);
        set_pull(mesh);
      }
      glUniform1i(mesh.uniform("has_tensors"), b.tensors ? 1 : 0);
      glBindBufferBase(GL_UNIFORM_BUFFER, 0, mesh_shading_[mi] ? mesh_shading_[mi] : ubo_[0]);
      glBindVertexArray(b.vao);
      glDrawElements(GL_TRIANGLES, b.count, GL_UNSIGNED_INT, nullptr);
    }
  }

  // What is drawn over the surfaces of sample k: the curves, then the volumes.
  void draw_overlays(int k) {
    const auto [ox, oy] = sample_offset(k);
    const glm::mat4 vp = view_projection(s_.camera, cf_, s_.width, s_.height, ox, oy, near_, far_);
    if (buffers_->curves.vao) {
      // Ribbons after the surfaces, depth-tested; their soft edges blend into the colour
      // only (the AOV attachments take the fragment as it is).
      glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo_[0]);
      const GlProgram& curve = program(ProgramKind::Curve);
      bind_samplers(curve);
      glUniformMatrix4fv(curve.uniform("view_projection"), 1, GL_FALSE, &vp[0][0]);
      glUniform1f(curve.uniform("half_width"), static_cast<float>(0.5 * s_.curve_width_px));
      glUniform1f(curve.uniform("halo_width"), static_cast<float>(s_.curve_halo_px));
      glUniform1f(curve.uniform("halo_gap"), static_cast<float>(halo_gap_));
      glUniform1f(curve.uniform("depth_bias"), static_cast<float>(s_.curve_depth_bias_px));
      glUniform3f(curve.uniform("halo_colour"), static_cast<float>(s_.background.r),
                  static_cast<float>(s_.background.g), static_cast<float>(s_.background.b));
      glEnablei(GL_BLEND, 0);
      glBlendFuncSeparatei(0, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      glBindVertexArray(buffers_->curves.vao);
      if (s_.curve_halo_px > 0) {
        // Halos first, into the colour and depth only (the mask and AOVs keep what lies
        // below): curves drawn next pass where they lie within the gap behind a halo.
        glUniform1i(curve.uniform("halo_pass"), 1);
        glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
        for (GLuint i = 1; i < GLuint{kAttachments}; ++i) glColorMaski(i, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDrawElements(GL_TRIANGLES, buffers_->curves.count, GL_UNSIGNED_INT, nullptr);
        for (GLuint i = 0; i < GLuint{kAttachments}; ++i) glColorMaski(i, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      }
      glUniform1i(curve.uniform("halo_pass"), 0);
      glDrawElements(GL_TRIANGLES, buffers_->curves.count, GL_UNSIGNED_INT, nullptr);
      glDisablei(GL_BLEND, 0);
    }
    if (!buffers_->volumes.empty()) draw_volumes(k, vp);
  }

  // The volumes over everything drawn so far, each ray up to the frame's depth; the last
  // volume first, as the cpu pass composites them. Colour only: mask and AOVs stay.
  void draw_volumes(int k, const glm::mat4& vp) {
    glBlitNamedFramebuffer(fbo_, depth_fbo_, 0, 0, s_.width, s_.height, 0, 0, s_.width, s_.height, GL_DEPTH_BUFFER_BIT,
                           GL_NEAREST);
    const GlProgram& p = program(ProgramKind::Volume);
    bind_samplers(p);
    bind_volume_samplers(p);
    glUniform1i(p.uniform("transfer"), 6);
    glUniform1i(p.uniform("scene_depth"), 7);
    glBindTextureUnit(7, depth_copy_);
    const glm::mat4 inverse_vp(glm::inverse(glm::dmat4(vp)));
    glUniformMatrix4fv(p.uniform("inverse_view_projection"), 1, GL_FALSE, &inverse_vp[0][0]);
    glUniform1i(p.uniform("sample_index"), k);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo_[0]);
    glDisable(GL_DEPTH_TEST);
    for (GLuint i = 1; i < GLuint{kAttachments}; ++i) glColorMaski(i, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnablei(GL_BLEND, 0);
    glBindVertexArray(empty_vao_);
    for (auto it = buffers_->volumes.rbegin(); it != buffers_->volumes.rend(); ++it) {
      const geom::VolumeObject& v = *it->object;
      bind_volume(p, it->textures);
      glBindTextureUnit(6, it->transfer);
      const glm::dmat4& m = v.volume->world_to_index();
      float rows[12];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) rows[4 * r + c] = static_cast<float>(m[c][r]);
      glUniform4fv(p.uniform("volume_to_index"), 3, rows);
      const glm::ivec3 n = v.volume->dims();
      glUniform3i(p.uniform("volume_dims"), n.x, n.y, n.z);
      const bool mip = v.mode == geom::VolumeMode::Mip;
      glUniform1i(p.uniform("volume_mode"), mip ? 1 : 0);
      glUniform1f(p.uniform("volume_step"), static_cast<float>(v.step));
      glUniform2f(p.uniform("gradient_ramp"), static_cast<float>(v.gradient_lo), static_cast<float>(v.gradient_hi));
      glUniform2f(p.uniform("transfer_window"), static_cast<float>(v.transfer->lo()), static_cast<float>(v.transfer->hi()));
      glUniform1i(p.uniform("transfer_points"), static_cast<GLint>(v.transfer->points().size()));
      if (mip) {
        glBlendEquationi(0, GL_MAX);
      } else {  // premultiplied over; the alpha channel (the mask) keeps its value
        glBlendEquationi(0, GL_FUNC_ADD);
        glBlendFuncSeparatei(0, GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
      }
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glBlendEquationi(0, GL_FUNC_ADD);
    glDisablei(GL_BLEND, 0);
    for (GLuint i = 0; i < GLuint{kAttachments}; ++i) glColorMaski(i, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_DEPTH_TEST);
  }

  [[nodiscard]] bool analysis() const { return analysis_; }
  [[nodiscard]] GLuint colour_texture() const { return targets_[0]; }

  // Replaces the colour attachment (RGBA floats, rows bottom-up): a map's colours go in
  // before the curves and volumes are drawn over them.
  void write_colour(const std::vector<float>& rgba) {
    glTextureSubImage2D(targets_[0], 0, 0, 0, s_.width, s_.height, GL_RGBA, GL_FLOAT, rgba.data());
  }

  // Attachment `i` as RGBA floats, rows bottom-up as GL gives them.
  const std::vector<float>& read(int attachment) {
    pixels_.resize(static_cast<std::size_t>(s_.width) * s_.height * 4);
    glNamedFramebufferReadBuffer(fbo_, GL_COLOR_ATTACHMENT0 + attachment);
    glReadPixels(0, 0, s_.width, s_.height, GL_RGBA, GL_FLOAT, pixels_.data());
    return pixels_;
  }

 private:
  // The draft's pull direction (curvature.glsl): as given, or the view's up.
  void set_pull(const GlProgram& p) const {
    const glm::vec3 pull(glm::normalize(s_.analysis.pull ? *s_.analysis.pull : s_.camera.up));
    glUniform3f(p.uniform("pull"), pull.x, pull.y, pull.z);
  }

  const GlProgram& program(ProgramKind kind) { return programs_.get(variant_, kind); }

  ProgramCache& programs_;
  ShaderVariant variant_;
  GLuint empty_vao_;
  const RenderSettings& s_;
  bool analysis_ = false;
  int attachments_ = kAnalysisAttachment;
  geom::CameraFrame cf_;
  PatternFrame pattern_;
  double near_ = 0, far_ = 1;
  GLuint ubo_[2]{}, textures_[3]{};
  GLuint targets_[kAttachments]{}, fbo_ = 0;  // the renderer's FrameTargets, kept between frames
  std::unique_ptr<SceneBuffers> own_;  // the scene's buffers, unless kept between frames
  SceneBuffers* buffers_ = nullptr;
  std::vector<GLuint> mesh_shading_;  // per mesh: its own (tinted) parameter block, or 0
  GLuint depth_copy_ = 0, depth_fbo_ = 0;  // FrameTargets' too
  FrameTargets* release_targets_ = nullptr;  // set where they are too big to keep
  double halo_gap_ = 0;
  std::vector<float> pixels_;
};

namespace {
// The settings this backend renders; what only the cpu backend does is refused by name.
void check_supported(const RenderSettings& s) {
  if (auto e = validate(s); !e.empty()) throw std::runtime_error(e);
  if (s.exact_normals)
    throw std::runtime_error("exact normals are evaluated by the cpu backend only (use --backend cpu)");
}

}  // namespace

namespace {
// The analysis channels of the frame from the analyses' attachment (k1, k2, sin(draft), light:
// negative where no curvature, 0 where no analysed surface), the mask and k1's direction
// (the depth attachment's yzw): NaN on a hit without a value, as the cpu backend writes.
void write_analysis_aovs(Frame& frame, const std::vector<float>& analysis, const std::vector<float>& colour,
                         std::vector<float> depth) {
  const std::size_t channels = frame.aovs.size();
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const std::size_t gl = (static_cast<std::size_t>(frame.height - 1 - y) * frame.width + x) * 4;
      if (colour[gl + 3] == 0) continue;  // background: 0, as every channel
      const float* a = &analysis[gl];
      const bool analysed = a[3] != 0, curved = a[3] > 0;
      core::Curvature c;
      c.k1 = a[0], c.k2 = a[1];
      c.d1 = {depth[gl + 1], depth[gl + 2], depth[gl + 3]};
      float* out = frame.aov_data.data() + frame.pixel(x, y) * channels;
      for (std::size_t ch = 0; ch < channels; ++ch) {
        const Aov aov = frame.aovs[ch];
        if (!is_analysis(aov)) continue;
        double v = NAN;
        using Q = core::CurvatureQuantity;
        switch (aov) {
          case Aov::Draft: v = analysed ? core::degrees(std::asin(static_cast<double>(a[2]))) : NAN; break;
          case Aov::K1: v = curved ? core::value(c, Q::K1) : NAN; break;
          case Aov::K2: v = curved ? core::value(c, Q::K2) : NAN; break;
          case Aov::Mean: v = curved ? core::value(c, Q::Mean) : NAN; break;
          case Aov::Gauss: v = curved ? core::value(c, Q::Gauss) : NAN; break;
          case Aov::Radius: v = curved ? core::value(c, Q::Radius) : NAN; break;
          case Aov::ShapeIndex: v = curved ? core::value(c, Q::ShapeIndex) : NAN; break;
          case Aov::Curvedness: v = curved ? core::value(c, Q::Curvedness) : NAN; break;
          case Aov::Dir1X: v = curved ? c.d1.x : NAN; break;
          case Aov::Dir1Y: v = curved ? c.d1.y : NAN; break;
          case Aov::Dir1Z: v = curved ? c.d1.z : NAN; break;
          default: break;
        }
        out[ch] = static_cast<float>(v);
      }
    }
}
}  // namespace

Frame GlRenderer::render(const geom::Scene& scene, const RenderSettings& s) {
  check_supported(s);
  context_->make_current();
  Prepared prepared(*state_, scene, s);
  Frame frame(s.width, s.height, s.aovs);
  // Samples summed in doubles; one sample goes straight into the frame (at 1400x1100 the
  // sum is 37 MB, and so is each copy of an attachment: none is made that is not needed).
  std::vector<double> sum(s.spp > 1 ? static_cast<std::size_t>(s.width) * s.height * 3 : 0, 0.0);
  // GL rows run bottom-up; the frame's row 0 is the top.
  const auto texel = [&](const std::vector<float>& pixels, int x, int y, int c) {
    return pixels[(static_cast<std::size_t>(s.height - 1 - y) * s.width + x) * 4 + c];
  };
  // Channel -> (attachment, component), as written by outputs.glsl.
  const auto where = [](Aov a) -> std::pair<int, int> {
    switch (a) {
      case Aov::Mask: return {0, 3};
      case Aov::SC: return {1, 0};
      case Aov::SH: return {1, 1};
      case Aov::Fade: return {1, 2};
      case Aov::Alpha: return {1, 3};
      case Aov::NdotL: return {2, 0};
      case Aov::NX: return {2, 1};
      case Aov::NY: return {2, 2};
      case Aov::NZ: return {2, 3};
      case Aov::Depth: return {3, 0};
      default: break;  // the analysis channels: from their own attachment (write_analysis_aovs)
    }
    return {0, 3};
  };
  // A curvature or draft map: each texel's value and light (analysis.w: 0 where no analysed
  // surface was drawn) coloured by core, as on the cpu, into the colour attachment before
  // the curves and volumes are drawn over it. The range comes from the centre sample.
  const bool map = s.analysis.kind != core::AnalysisKind::None;
  const std::size_t pixels = static_cast<std::size_t>(s.width) * s.height;
  const auto map_samples = [&](const std::vector<float>& analysis, std::vector<float>& value,
                               std::vector<float>& light) {
    value.assign(pixels, NAN), light.assign(pixels, 0.0f);
    for (std::size_t i = 0; i < pixels; ++i) {
      const float* a = &analysis[4 * i];
      light[i] = std::abs(a[3]);
      if (s.analysis.kind == core::AnalysisKind::Draft) {
        value[i] = static_cast<float>(std::asin(static_cast<double>(a[2])));
      } else if (a[3] > 0) {
        core::Curvature c;
        c.k1 = a[0], c.k2 = a[1];
        value[i] = static_cast<float>(core::value(c, s.analysis.quantity));
      }
    }
  };
  std::vector<float> value, light;
  std::pair<double, double> range{0, 1};
  if (map) {
    prepared.draw_surfaces(0);
    map_samples(prepared.read(kAnalysisAttachment), value, light);
    range = map_range(s, value, light, 1);
    if (s.analysis.kind == core::AnalysisKind::Curvature) frame.analysis_range = range;
  }
  for (int k = 0; k < s.spp; ++k) {
    prepared.draw_surfaces(k);
    if (map) {
      std::vector<float> colour = prepared.read(0);  // a copy: read() reuses its buffer
      map_samples(prepared.read(kAnalysisAttachment), value, light);
      for (std::size_t i = 0; i < pixels; ++i) {
        if (light[i] == 0) continue;
        const core::Rgb c = map_colour(value[i], light[i], range, s);
        for (int ch = 0; ch < 3; ++ch) colour[4 * i + ch] = static_cast<float>(c[ch]);
      }
      prepared.write_colour(colour);
    }
    prepared.draw_overlays(k);
    const std::vector<float>& read_colour = prepared.read(0);  // until the next read()
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x)
        for (int c = 0; c < 3; ++c) {
          const std::size_t i = frame.pixel(x, y) * 3 + c;
          if (s.spp == 1) frame.rgb[i] = texel(read_colour, x, y, c);
          else sum[i] += texel(read_colour, x, y, c);
        }
    // The analyses' AOVs read the centre sample's colour after the other attachments.
    const std::vector<float> colour =
        k == 0 && prepared.analysis() && !s.aovs.empty() ? read_colour : std::vector<float>();
    if (k == 0 && !s.aovs.empty()) {
      for (int attachment = 0; attachment < kAnalysisAttachment; ++attachment) {
        bool needed = false;
        for (Aov a : s.aovs) needed = needed || (!is_analysis(a) && where(a).first == attachment);
        if (!needed) continue;
        const std::vector<float>& pixels_read = prepared.read(attachment);
        for (std::size_t c = 0; c < s.aovs.size(); ++c) {
          if (is_analysis(s.aovs[c])) continue;
          const auto [att, comp] = where(s.aovs[c]);
          if (att != attachment) continue;
          for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x)
              frame.aov_data[frame.pixel(x, y) * s.aovs.size() + c] = texel(pixels_read, x, y, comp);
        }
      }
      if (prepared.analysis()) {
        const std::vector<float> analysis = prepared.read(kAnalysisAttachment);
        write_analysis_aovs(frame, analysis, colour, prepared.read(3));
      }
    }
    if (s.progress) s.progress(static_cast<double>(k + 1) / s.spp);
  }
  if (s.spp > 1)
    for (std::size_t i = 0; i < sum.size(); ++i) frame.rgb[i] = static_cast<float>(sum[i] / s.spp);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    throw std::runtime_error("OpenGL error " + std::to_string(e) + " while rendering");
  return frame;
}

void GlRenderer::finish() {
  context_->make_current();
  glFinish();
}

bool GlRenderer::renders_to_texture(const RenderSettings& s) {
  return s.aovs.empty() && s.analysis.kind == core::AnalysisKind::None;
}

void GlRenderer::delay_programs_for_testing(int polls) { state_->programs.delay_for_testing(polls); }

bool GlRenderer::render_to_texture(const geom::Scene& scene, const RenderSettings& asked, FrameTexture& target,
                                   bool wait_for_programs) {
  check_supported(asked);
  if (!renders_to_texture(asked))
    throw std::invalid_argument("AOVs and analysis maps are read back: render() them, not render_to_texture()");
  context_->make_current();
  bool own_look = true;
  RenderSettings s = asked;
  if (!wait_for_programs && !programs_ready(scene, asked) && state_->last_look) {
    const RenderSettings last = state_->last_look->applied_to(asked);
    if (programs_ready(scene, last)) s = last, own_look = false;  // else nothing to draw meanwhile: wait
  }
  Prepared prepared(*state_, scene, s, true);
  if (!state_->resolve)
    state_->resolve = std::make_unique<GlProgram>("resolve", std::vector<std::string>{"fullscreen.vert"},
                                                  std::vector<std::string>{"resolve.frag"}, "");
  target.reserve_drawn(s.width, s.height);
  struct Framebuffer {  // deleted also where a draw throws
    GLuint id = 0;
    ~Framebuffer() { glDeleteFramebuffers(1, &id); }
  } framebuffer;
  glCreateFramebuffers(1, &framebuffer.id);
  const GLuint shown = framebuffer.id;
  glNamedFramebufferTexture(shown, GL_COLOR_ATTACHMENT0, target.id(), 0);
  const float zero[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(shown, GL_COLOR, 0, zero);
  for (int k = 0; k < s.spp; ++k) {
    prepared.draw(k);
    // The sample into the shown texture with weight 1/spp.
    glBindFramebuffer(GL_FRAMEBUFFER, shown);
    glViewport(0, 0, s.width, s.height);
    glDisable(GL_DEPTH_TEST);
    glEnablei(GL_BLEND, 0);
    glBlendColor(0, 0, 0, 1.0f / static_cast<float>(s.spp));
    glBlendFunci(0, GL_CONSTANT_ALPHA, GL_ONE);
    glUseProgram(state_->resolve->id());
    glUniform1i(state_->resolve->uniform("sample_colour"), 0);
    glBindTextureUnit(0, prepared.colour_texture());
    glBindVertexArray(state_->empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisablei(GL_BLEND, 0);
    glEnable(GL_DEPTH_TEST);
    if (s.progress) s.progress(static_cast<double>(k + 1) / s.spp);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBlendFunci(0, GL_ONE, GL_ZERO);  // the defaults again
  glBlendColor(0, 0, 0, 0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    throw std::runtime_error("OpenGL error " + std::to_string(e) + " while rendering");
  if (own_look) state_->last_look = Look(asked);  // drawn: a look whose programs work
  return own_look;
}

bool GlRenderer::programs_ready(const geom::Scene& scene, const RenderSettings& s) {
  context_->make_current();
  bool all = true;
  for (const auto& [variant, kind] : programs_drawn(scene, s)) all = state_->programs.ready(variant, kind) && all;
  return all;
}

std::vector<double> GlRenderer::frame_seconds(const geom::Scene& scene, const RenderSettings& s, int warmup,
                                              int frames) {
  check_supported(s);
  context_->make_current();
  Prepared prepared(*state_, scene, s, renders_to_texture(s));  // as the viewer draws it
  for (int k = 0; k < warmup; ++k) prepared.draw(0);
  glFinish();
  std::vector<double> seconds;
  for (int k = 0; k < frames; ++k) {
    const auto start = std::chrono::steady_clock::now();
    prepared.draw(0);
    glFinish();  // the GPU's work, not just its submission
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    throw std::runtime_error("OpenGL error " + std::to_string(e) + " while rendering");
  return seconds;
}

}  // namespace cs::render::gl
