#include "cs/io/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <fstream>
#include <limits>

#include "cs/io/io_error.h"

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

}  // namespace

geom::TriangleMesh import_mesh(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw IoError(file, "no such file");
  if (std::filesystem::is_directory(file, ec)) throw IoError(file, "is a directory");
  check_ply_header(file);
  Assimp::Importer importer;
  // Points and lines are removed rather than kept as degenerate triangles.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                         aiProcess_SortByPType | aiProcess_GenSmoothNormals | aiProcess_FindInvalidData);
  if (!scene) throw IoError(file, std::string("cannot import: ") + importer.GetErrorString());

  geom::TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if (!(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const std::size_t base = mesh.positions.size();
    if (base + in->mNumVertices > std::numeric_limits<std::uint32_t>::max())
      throw IoError(file, "more than 2^32 - 1 vertices");
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      mesh.positions.emplace_back(p.x, p.y, p.z);
      const aiVector3D n = in->mNormals ? in->mNormals[v] : aiVector3D(0, 0, 0);
      mesh.normals.emplace_back(n.x, n.y, n.z);
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) mesh.indices.push_back(static_cast<std::uint32_t>(base + face.mIndices[k]));
    }
  }
  if (mesh.indices.empty()) throw IoError(file, "has no triangles");
  // Normals assimp could not make (degenerate faces) are recomputed from the faces.
  bool usable = true;
  for (const glm::vec3& n : mesh.normals) usable = usable && std::isfinite(n.x) && (n.x != 0 || n.y != 0 || n.z != 0);
  if (!usable) geom::compute_vertex_normals(mesh);
  if (auto e = geom::validate(mesh); !e.empty()) throw IoError(file, e);
  return mesh;
}

}  // namespace cs::io
