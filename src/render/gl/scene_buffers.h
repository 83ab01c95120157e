#pragma once
// A scene's geometry on the GPU: meshes, curve ribbons, isosurface and volume samples,
// transfer functions. None of it depends on the camera or the shading, so the viewer keeps
// one between frames (GlRenderer::keep_uploaded) instead of uploading a big model again.
#include <epoxy/gl.h>

#include <vector>

#include <cs/geom/scene.h>

namespace cs::render::gl {

class GlProgram;

// A texture of RGBA float texels, clamped at the edges; linear or nearest filtering.
GLuint make_texture(int width, int height, const float* data, bool linear);

struct MeshBuffers {
  GLuint vao = 0, positions = 0, normals = 0, indices = 0;
  GLuint extra[5]{};  // curves: tangents, sides, the other end's tangents, colours at both ends
  GLsizei count = 0;
  bool has_normals = false;
  GLuint tensors = 0;  // meshes: the vertices' curvature tensors (locations 2 and 3), once asked for
};

// A volume's samples on the GPU (volume_sampling.glsl): as integer codes where they are
// (8 or 16 bits a sample, geom::integer_coding), else floats; its stored gradients if any.
struct VolumeTextures {
  GLuint samples = 0, gradients = 0, bricks = 0;
  float coding[4] = {1, 0, 0, 0};  // as volume_coding
};

// Binds `t` to units 3, 5 and 8 and sets `p`'s volume_coding.
void bind_volume(const GlProgram& p, const VolumeTextures& t);

class SceneBuffers {
 public:
  // Uploads `scene`; throws std::runtime_error naming what the backend cannot draw or what
  // does not fit into GPU memory.
  explicit SceneBuffers(const geom::Scene& scene);
  ~SceneBuffers();
  SceneBuffers(const SceneBuffers&) = delete;
  SceneBuffers& operator=(const SceneBuffers&) = delete;

  struct Volume {
    const geom::VolumeObject* object;
    VolumeTextures textures;
    GLuint transfer;  // control points (volume.frag's transfer_at)
  };
  std::vector<geom::ShaderForm> forms;           // per analytic surface
  std::vector<VolumeTextures> surface_volumes;  // per surface: an isosurface's samples, else none
  std::vector<MeshBuffers> meshes;
  MeshBuffers curves;  // vao 0: no curves
  std::vector<Volume> volumes;
  geom::Bounds bounds;  // the scene's, for the depth range (a big mesh's take a pass over it)

  // Uploads the meshes' curvature tensors (once), for the curvature channels and maps:
  // theirs, else the exact surfaces' at the vertices (CAD parts), else estimated
  // (geom/mesh_curvature.h).
  void add_curvature(const geom::Scene& scene);

  // The bytes the meshes' buffers hold on the GPU (positions, normals, indices, tensors), as
  // the driver reports them (GL_BUFFER_SIZE).
  [[nodiscard]] long long mesh_bytes() const;

 private:
  void release_all();
};

}  // namespace cs::render::gl
