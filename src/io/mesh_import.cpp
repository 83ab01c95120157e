#include "cs/io/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <assimp/ProgressHandler.hpp>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "cs/io/binary_stl.h"
#include "cs/io/file_extension.h"
#include "cs/io/io_error.h"

#include <cs/geom/smooth_normals.h>

namespace cs::io {

namespace {

// assimp 5.2's PLY reader loops for ever on a header without "end_header"; refuse such a
// file before it gets there.
void check_ply_header(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("ply", 0) == 0 && head.find("end_header") == std::string::npos)
    throw IoError(file, "PLY header has no end_header");
}

// What assimp's readers report as errors while they go on (an index out of range, NaNs):
// collected, so that a failure names the cause and a recovery becomes a warning.
class AssimpErrors : public Assimp::LogStream {
 public:
  static AssimpErrors& instance() {
    static AssimpErrors* errors = [] {
      auto* e = new AssimpErrors;  // owned by assimp's logger from here on
      Assimp::DefaultLogger::create("", Assimp::Logger::NORMAL, 0u);  // no default streams
      Assimp::DefaultLogger::get()->attachStream(e, Assimp::Logger::Err);
      return e;
    }();
    return *errors;
  }
  void write(const char* message) override {
    std::string m(message);
    // "Error, T0: OFF: Vertex index is out of range\n" -> "OFF: Vertex index is out of range"
    if (const auto colon = m.find(": "); m.rfind("Error", 0) == 0 && colon != std::string::npos) m.erase(0, colon + 2);
    while (!m.empty() && (m.back() == '\n' || m.back() == '\r')) m.pop_back();
    messages.push_back(m);
  }
  std::vector<std::string> messages;
};

std::mutex import_mutex;  // assimp's logger is global

}  // namespace

namespace {

// One aiMesh under a node's world transform, as a TriangleMesh (normals empty if the file has none).
geom::TriangleMesh convert(const std::filesystem::path& file, const aiMesh& in, const aiMatrix4x4& transform,
                           std::size_t& degenerate) {
  if (in.mNumVertices > std::numeric_limits<std::uint32_t>::max()) throw IoError(file, "more than 2^32 - 1 vertices");
  aiMatrix3x3 normal_matrix(transform);
  normal_matrix.Inverse().Transpose();
  geom::TriangleMesh mesh;
  mesh.positions.reserve(in.mNumVertices);
  for (unsigned v = 0; v < in.mNumVertices; ++v) {
    const aiVector3D p = transform * in.mVertices[v];
    mesh.positions.emplace_back(p.x, p.y, p.z);
    if (in.mNormals) {
      aiVector3D n = normal_matrix * in.mNormals[v];
      n.NormalizeSafe();
      mesh.normals.emplace_back(n.x, n.y, n.z);
    }
  }
  for (unsigned f = 0; f < in.mNumFaces; ++f) {
    const aiFace& face = in.mFaces[f];
    if (face.mNumIndices != 3) continue;
    const unsigned a = face.mIndices[0], b = face.mIndices[1], c = face.mIndices[2];
    if (a < in.mNumVertices && b < in.mNumVertices && c < in.mNumVertices) {
      const glm::dvec3 pa(mesh.positions[a]), pb(mesh.positions[b]), pc(mesh.positions[c]);
      if (glm::length(glm::cross(pb - pa, pc - pa)) == 0.0) {  // repeated or collinear corners
        ++degenerate;
        continue;
      }
    }
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
  }
  return mesh;
}

void collect(const std::filesystem::path& file, const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             std::vector<geom::TriangleMesh>& out, std::size_t& degenerate) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& m = *scene.mMeshes[node.mMeshes[i]];
    if (m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) out.push_back(convert(file, m, transform, degenerate));
  }
  for (unsigned i = 0; i < node.mNumChildren; ++i) collect(file, scene, *node.mChildren[i], transform, out, degenerate);
}

// What every imported mesh gets last: smooth normals where it has none, no spare capacity
// (a 10M-triangle mesh would keep 80 MB), and a check that it can be rendered.
void finish_mesh(const std::filesystem::path& file, geom::TriangleMesh& m, double crease) {
  if (m.normals.empty()) geom::smooth_normals(m, crease);
  m.positions.shrink_to_fit();
  m.normals.shrink_to_fit();
  m.indices.shrink_to_fit();
  if (auto e = geom::validate(m); !e.empty()) throw IoError(file, e);
}

std::string degenerate_warning(std::size_t degenerate) {
  return std::to_string(degenerate) + " degenerate (zero-area) triangles skipped";
}

// Binary STL through our streaming reader (cs/io/binary_stl.h says why not assimp's).
geom::TriangleMesh import_binary_stl(const std::filesystem::path& file, std::uint32_t triangles,
                                     const MeshImportOptions& options) {
  // Reading and welding take about four fifths of the time, the normals the rest.
  BinaryStl stl;
  try {
    stl = read_binary_stl(file, triangles, [&](double f) {
      if (options.progress) options.progress(0.8 * f);
    });
  } catch (const std::length_error& e) {  // more vertices than 32-bit indices reach
    throw IoError(file, e.what());
  }
  if (stl.mesh.indices.empty())
    throw IoError(file, stl.degenerate > 0 ? "no triangles (all " + std::to_string(stl.degenerate) + " are degenerate)"
                                           : std::string("has no triangles"));
  if (stl.degenerate > 0 && options.warning) options.warning(degenerate_warning(stl.degenerate));
  if (options.progress) options.progress(0.8);
  try {
    finish_mesh(file, stl.mesh, options.crease);
  } catch (const std::length_error& e) {
    throw IoError(file, e.what());
  }
  if (options.progress) options.progress(1.0);
  return std::move(stl.mesh);
}

bool usable_normals(const geom::TriangleMesh& m) {
  if (m.normals.size() != m.positions.size()) return false;
  for (const glm::vec3& n : m.normals)
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z) || (n.x == 0 && n.y == 0 && n.z == 0))
      return false;
  return true;
}

}  // namespace

std::vector<geom::TriangleMesh> import_meshes(const std::filesystem::path& file, const MeshImportOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw IoError(file, "no such file");
  if (std::filesystem::is_directory(file, ec)) throw IoError(file, "is a directory");
  if (std::filesystem::file_size(file, ec) == 0 && !ec) throw IoError(file, "is empty");
  check_ply_header(file);
  if (lower_extension(file) == ".stl")
    if (const auto triangles = binary_stl_triangles(file)) {
      std::vector<geom::TriangleMesh> meshes;  // (a braced list would copy the mesh)
      meshes.push_back(import_binary_stl(file, *triangles, options));
      return meshes;
    }
  const std::lock_guard lock(import_mutex);
  AssimpErrors& errors = AssimpErrors::instance();
  errors.messages.clear();
  Assimp::Importer importer;
  // Reading takes most of the time; welding and normals the last tenth.
  struct Progress : Assimp::ProgressHandler {
    std::function<void(double)> report;
    bool Update(float fraction) override {
      if (report && fraction >= 0) report(0.9 * std::min(fraction, 1.0f));
      return true;  // never cancel
    }
  };
  if (options.progress) {
    auto* handler = new Progress;  // the importer owns and deletes it
    handler->report = options.progress;
    importer.SetProgressHandler(handler);
  }
  // Points and lines are removed rather than kept as degenerate triangles.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // No aiProcess_JoinIdenticalVertices: it takes most of the load time of a large STL, and
  // geom::weld_vertices does the same in a fraction of it.
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_FindInvalidData);
  if (!scene || !scene->mRootNode) {
    for (const std::string& m : errors.messages)
      if (m.find("INF/NAN") != std::string::npos)
        throw IoError(file, "non-finite coordinates (NaN or infinity): " + m);
    throw IoError(file, std::string("cannot import: ") + importer.GetErrorString());
  }
  // Bad normals are not worth a warning: such meshes get computed normals anyway.
  if (options.warning)
    for (const std::string& m : errors.messages)
      if (m.find("mesh normals") == std::string::npos) options.warning("the reader recovered from: " + m);

  std::vector<geom::TriangleMesh> meshes;
  std::size_t degenerate = 0;
  collect(file, *scene, *scene->mRootNode, aiMatrix4x4(), meshes, degenerate);
  std::erase_if(meshes, [](const geom::TriangleMesh& m) { return m.indices.empty(); });
  if (meshes.empty())
    throw IoError(file, degenerate > 0 ? "no triangles (all " + std::to_string(degenerate) + " are degenerate)"
                                       : std::string("has no triangles"));
  if (degenerate > 0 && options.warning)
    options.warning(degenerate_warning(degenerate));
  // An STL's normals are its facets' (every corner of a facet has the facet's normal):
  // they would keep every triangle apart. Smooth normals with creases are computed instead.
  const std::string ext = lower_extension(file);
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    geom::TriangleMesh& m = meshes[i];
    if (options.progress) options.progress(0.9 + 0.1 * static_cast<double>(i) / static_cast<double>(meshes.size()));
    if (ext == ".stl") m.normals.clear();
    if (!usable_normals(m)) m.normals.clear();
    geom::weld_vertices(m);
    finish_mesh(file, m, options.crease);
  }
  if (options.progress) options.progress(1.0);
  return meshes;
}

}  // namespace cs::io
