#include "scene_buffers.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cs/geom/brick_mask.h>
#include <cs/geom/iso_surface.h>
#include <cs/geom/mesh_curvature.h>
#include <cs/geom/polyline_tangents.h>

#include "gl_program.h"

namespace cs::render::gl {

// A texture of RGBA float texels, linear filtering, clamped at the edges.
GLuint make_texture(int width, int height, const float* data, bool linear) {
  GLuint t = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &t);
  glTextureStorage2D(t, 1, GL_RGBA32F, width, height);
  glTextureSubImage2D(t, 0, 0, 0, width, height, GL_RGBA, GL_FLOAT, data);
  const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
  glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, filter);
  glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, filter);
  glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

void bind_volume(const GlProgram& p, const VolumeTextures& t) {
  glBindTextureUnit(3, t.samples);
  glBindTextureUnit(5, t.gradients);
  glBindTextureUnit(8, t.bricks);
  glUniform4fv(p.uniform("volume_coding"), 1, t.coding);
}

namespace {

// A buffer of vec3 as vertex attribute `location` of the VAO.
GLuint vec3_attribute(GLuint vao, GLuint location, const std::vector<glm::vec3>& data) {
  GLuint buffer = 0;
  glCreateBuffers(1, &buffer);
  glNamedBufferStorage(buffer, static_cast<GLsizeiptr>(data.size() * sizeof(glm::vec3)), data.data(), 0);
  glVertexArrayVertexBuffer(vao, location, buffer, 0, sizeof(glm::vec3));
  glEnableVertexArrayAttrib(vao, location);
  glVertexArrayAttribFormat(vao, location, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao, location, location);
  return buffer;
}

MeshBuffers upload_mesh(const geom::TriangleMesh& m) {
  MeshBuffers b;
  glCreateVertexArrays(1, &b.vao);
  b.positions = vec3_attribute(b.vao, 0, m.positions);  // locations as in mesh.vert
  b.has_normals = !m.normals.empty();
  if (b.has_normals) b.normals = vec3_attribute(b.vao, 1, m.normals);
  glCreateBuffers(1, &b.indices);
  glNamedBufferStorage(b.indices, static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)),
                       m.indices.data(), 0);
  glVertexArrayElementBuffer(b.vao, b.indices);
  b.count = static_cast<GLsizei>(m.indices.size());
  if (glGetError() == GL_OUT_OF_MEMORY) throw std::runtime_error("mesh does not fit into GPU memory");
  return b;
}

// The scene's curves as ribbon quads (curve.vert): four vertices a segment, two at each end.
MeshBuffers upload_curves(const std::vector<std::vector<core::Vec3>>& curves,
                          const std::vector<std::vector<core::Rgb>>& colours) {
  std::vector<glm::vec3> position, other, tangent, other_tangent, colour, other_colour;
  std::vector<glm::vec2> side;  // (edge of the ribbon -1 | +1, end: +1 at a, -1 at b)
  std::vector<std::uint32_t> indices;
  for (std::size_t ci = 0; ci < curves.size(); ++ci) {
    const auto& c = curves[ci];
    if (c.size() < 2) continue;
    const std::vector<core::Vec3> tangents = geom::polyline_tangents(c);  // as the cpu pass
    // As the cpu pass: colours where every point has one, else white (the model's own).
    const bool tinted = colours.size() == curves.size() && colours[ci].size() == c.size();
    const auto colour_at = [&](std::size_t k) { return tinted ? glm::vec3(colours[ci][k]) : glm::vec3(1.0f); };
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
      const auto base = static_cast<std::uint32_t>(position.size());
      // Ends a (i) and b (i + 1); at b the image direction to the other end flips, so does the side.
      for (const auto& [here, there, end_sign] : {std::tuple{i, i + 1, 1.0f}, std::tuple{i + 1, i, -1.0f}})
        for (float edge : {-1.0f, 1.0f}) {
          position.emplace_back(c[here]);
          other.emplace_back(c[there]);
          tangent.emplace_back(tangents[here]);
          other_tangent.emplace_back(tangents[there]);
          colour.push_back(colour_at(here));
          other_colour.push_back(colour_at(there));
          side.emplace_back(edge, end_sign);
        }
      // Vertices: a-, a+, b-, b+ (edges in one frame: curve.vert flips b's image direction back).
      indices.insert(indices.end(), {base, base + 1, base + 2, base + 1, base + 3, base + 2});
    }
  }
  MeshBuffers b;
  glCreateVertexArrays(1, &b.vao);
  b.positions = vec3_attribute(b.vao, 0, position);
  b.normals = vec3_attribute(b.vao, 1, other);
  b.extra[0] = vec3_attribute(b.vao, 2, tangent);
  b.extra[2] = vec3_attribute(b.vao, 4, other_tangent);
  b.extra[3] = vec3_attribute(b.vao, 5, colour);
  b.extra[4] = vec3_attribute(b.vao, 6, other_colour);
  glCreateBuffers(1, &b.extra[1]);
  glNamedBufferStorage(b.extra[1], static_cast<GLsizeiptr>(side.size() * sizeof(glm::vec2)), side.data(), 0);
  glVertexArrayVertexBuffer(b.vao, 3, b.extra[1], 0, sizeof(glm::vec2));
  glEnableVertexArrayAttrib(b.vao, 3);
  glVertexArrayAttribFormat(b.vao, 3, 2, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(b.vao, 3, 3);
  glCreateBuffers(1, &b.indices);
  glNamedBufferStorage(b.indices, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(), 0);
  glVertexArrayElementBuffer(b.vao, b.indices);
  b.count = static_cast<GLsizei>(indices.size());
  if (glGetError() == GL_OUT_OF_MEMORY) throw std::runtime_error("curves do not fit into GPU memory");
  return b;
}

// A 3D texture of n texels of `format`, filled from `data` (`layout`, `type`), or an error
// naming what did not fit.
GLuint texture_3d(const glm::ivec3& n, GLenum format, GLenum layout, GLenum type, const void* data, bool linear = false) {
  GLuint t = 0;
  glCreateTextures(GL_TEXTURE_3D, 1, &t);
  glTextureStorage3D(t, 1, format, n.x, n.y, n.z);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of odd widths of bytes are packed
  glTextureSubImage3D(t, 0, 0, 0, 0, n.x, n.y, n.z, layout, type, data);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, linear ? GL_LINEAR : GL_NEAREST);
  glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, linear ? GL_LINEAR : GL_NEAREST);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) glTextureParameteri(t, wrap, GL_CLAMP_TO_EDGE);
  if (glGetError() == GL_OUT_OF_MEMORY) {
    glDeleteTextures(1, &t);
    throw std::runtime_error("the volume's " + std::to_string(n.x) + "x" + std::to_string(n.y) + "x" +
                             std::to_string(n.z) + " samples do not fit into GPU memory (use --backend cpu)");
  }
  return t;
}

template <class Code>
std::vector<Code> codes_of(const geom::ScalarVolume& v, const geom::IntegerCoding& c) {
  std::vector<Code> out(v.values().size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<Code>(std::lround((v.values()[i] - c.offset) / c.scale));
  return out;
}

// `bricks`: the bricks rays must not skip (nullptr: none are skipped).
VolumeTextures upload_volume(const geom::ScalarVolume& v, const geom::BrickMask* bricks) {
  GLint max_3d = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_3d);
  const glm::ivec3 n = v.dims();
  if (n.x > max_3d || n.y > max_3d || n.z > max_3d)
    throw std::runtime_error("the volume's " + std::to_string(n.x) + "x" + std::to_string(n.y) + "x" + std::to_string(n.z) +
                             " samples exceed the GL limit of " + std::to_string(max_3d) + " an axis (use --backend cpu)");
  VolumeTextures t;
  if (const auto c = geom::integer_coding(v)) {  // normalised: the texel reads code / (2^bits - 1)
    t.coding[0] = static_cast<float>(c->scale * ((1 << c->bits) - 1)), t.coding[1] = static_cast<float>(c->offset);
    t.samples = c->bits == 8 ? texture_3d(n, GL_R8, GL_RED, GL_UNSIGNED_BYTE, codes_of<std::uint8_t>(v, *c).data(), true)
                             : texture_3d(n, GL_R16, GL_RED, GL_UNSIGNED_SHORT, codes_of<std::uint16_t>(v, *c).data(), true);
  } else {
    t.samples = texture_3d(n, GL_R32F, GL_RED, GL_FLOAT, v.values().data(), true);
  }
  if (!v.stored_gradients().empty()) {
    t.coding[3] = 1;
    t.gradients = texture_3d(n, GL_RGB32F, GL_RGB, GL_FLOAT, v.stored_gradients().data(), true);
  }
  const unsigned char all = 1;
  t.bricks = bricks ? texture_3d(bricks->dims(), GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE, bricks->marks().data())
                    : texture_3d({1, 1, 1}, GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE, &all);
  return t;
}


void release(VolumeTextures& t) {
  const GLuint all[] = {t.samples, t.gradients, t.bricks};
  glDeleteTextures(3, all);
}

// A transfer function's control points (volume.frag's transfer_at): row 0 colour and
// opacity, row 1 position.
GLuint upload_transfer(const geom::TransferFunction& tf) {
  const auto& points = tf.points();
  const auto n = points.size();
  std::vector<float> data(n * 8, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const geom::TransferPoint& p = points[i];
    for (int c = 0; c < 3; ++c) data[4 * i + c] = static_cast<float>(p.rgb[c]);
    data[4 * i + 3] = static_cast<float>(p.opacity);
    data[4 * (n + i)] = static_cast<float>(p.at);
  }
  return make_texture(static_cast<int>(n), 2, data.data(), false);
}

void release(MeshBuffers& b) {
  const GLuint buffers[] = {b.positions, b.normals,  b.indices,  b.extra[0], b.extra[1],
                            b.extra[2],  b.extra[3], b.extra[4], b.tensors};
  glDeleteBuffers(9, buffers);
  glDeleteVertexArrays(1, &b.vao);
}

}  // namespace

SceneBuffers::SceneBuffers(const geom::Scene& scene) : bounds(scene.bounds()) {
  try {
    for (const auto& surface : scene.surfaces) {
      auto f = surface->shader_form();
      if (!f) throw std::runtime_error("the GL backend cannot draw scene '" + scene.name + "' (use --backend cpu)");
      forms.push_back(*f);
      // An isosurface's samples as 3D textures (none for other surfaces).
      VolumeTextures textures;
      if (const auto* iso = dynamic_cast<const geom::IsoSurface*>(surface.get()))
        textures = upload_volume(iso->volume(), &iso->crossing_bricks());
      surface_volumes.push_back(textures);
    }
    for (const geom::VolumeObject& v : scene.volumes) {
      // DVR skips the bricks where the transfer function is nowhere opaque, as the cpu does.
      std::optional<geom::BrickMask> opaque;
      if (v.mode == geom::VolumeMode::Dvr) opaque = geom::opaque_bricks(*v.volume, *v.transfer);
      volumes.push_back({&v, upload_volume(*v.volume, opaque ? &*opaque : nullptr), upload_transfer(*v.transfer)});
    }
    if (!scene.curves.empty()) curves = upload_curves(scene.curves, scene.curve_colours);
    for (const auto& m : scene.meshes) meshes.push_back(upload_mesh(m));
  } catch (...) {
    release_all();  // what was uploaded before the failure
    throw;
  }
}

SceneBuffers::~SceneBuffers() { release_all(); }

void SceneBuffers::add_curvature(const geom::Scene& scene) {
  for (std::size_t i = 0; i < meshes.size() && i < scene.meshes.size(); ++i) {
    MeshBuffers& b = meshes[i];
    if (b.tensors) continue;
    const geom::TriangleMesh& m = scene.meshes[i];
    // Theirs; else exact at the vertices where a B-rep is behind them; else estimated.
    std::vector<core::CurvatureTensor> estimated;
    if (m.curvature.size() != m.positions.size())
      estimated = scene.exact_normals ? geom::exact_vertex_curvature(m, static_cast<unsigned>(i), *scene.exact_normals)
                                      : geom::estimate_vertex_curvature(m);
    const std::vector<core::CurvatureTensor>& t = estimated.empty() ? m.curvature : estimated;
    static_assert(sizeof(core::CurvatureTensor) == 6 * sizeof(float));  // xx yy zz | xy xz yz
    glCreateBuffers(1, &b.tensors);
    glNamedBufferStorage(b.tensors, static_cast<GLsizeiptr>(t.size() * sizeof(core::CurvatureTensor)), t.data(), 0);
    for (GLuint location : {2u, 3u}) {  // as mesh.vert
      glVertexArrayVertexBuffer(b.vao, location, b.tensors, (location - 2) * 3 * sizeof(float), sizeof(core::CurvatureTensor));
      glEnableVertexArrayAttrib(b.vao, location);
      glVertexArrayAttribFormat(b.vao, location, 3, GL_FLOAT, GL_FALSE, 0);
      glVertexArrayAttribBinding(b.vao, location, location);
    }
    if (glGetError() == GL_OUT_OF_MEMORY) throw std::runtime_error("the curvature tensors do not fit into GPU memory");
  }
}

long long SceneBuffers::mesh_bytes() const {
  long long bytes = 0;
  for (const MeshBuffers& b : meshes)
    for (const GLuint buffer : {b.positions, b.normals, b.indices, b.tensors}) {
      if (!buffer) continue;
      GLint64 size = 0;
      glGetNamedBufferParameteri64v(buffer, GL_BUFFER_SIZE, &size);
      bytes += size;
    }
  return bytes;
}

void SceneBuffers::release_all() {
  for (MeshBuffers& b : meshes) release(b);
  meshes.clear();
  if (curves.vao) release(curves);
  curves = {};
  for (VolumeTextures& t : surface_volumes) release(t);
  surface_volumes.clear();
  for (Volume& v : volumes) {
    release(v.textures);
    glDeleteTextures(1, &v.transfer);
  }
  volumes.clear();
}

}  // namespace cs::render::gl
