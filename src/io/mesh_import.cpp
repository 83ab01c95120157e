#include "cs/io/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/DefaultIOSystem.h>
#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <assimp/ProgressHandler.hpp>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "cs/io/binary_stl.h"
#include "cs/io/file_extension.h"
#include "cs/io/io_error.h"
#include "cs/io/isolated_read.h"
#include "cs/io/mesh_header_check.h"
#include "byte_stream.h"
#include "cs/io/ply_check.h"

#include <cs/geom/smooth_normals.h>

namespace cs::io {

namespace {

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

// assimp opens the files a model refers to (glTF buffers and images, OBJ mtllib, ...)
// through this: those outside the model's folder are refused, and remembered for the message.
class FolderIoSystem : public Assimp::DefaultIOSystem {
 public:
  FolderIoSystem(std::filesystem::path model, bool allow_external)
      : model_(std::move(model)), folder_(model_.parent_path().empty() ? "." : model_.parent_path()),
        allow_external_(allow_external) {}
  bool Exists(const char* file) const override { return allowed(file) && Assimp::DefaultIOSystem::Exists(file); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (std::strpbrk(mode, "wa+")) return nullptr;  // a reader has nothing to write
    if (!allowed(file)) return nullptr;
    return Assimp::DefaultIOSystem::Open(file, mode);
  }
  // The first reference that was refused (as the file writes it), or empty, and where it leads.
  [[nodiscard]] const std::string& refused() const { return refused_; }
  [[nodiscard]] const std::filesystem::path& refused_path() const { return refused_path_; }

 private:
  // assimp names a reference as the model's folder joined with the file's text ("dir/" +
  // "/etc/passwd" for an absolute one), or as the text alone: the text is taken back out, so
  // that an absolute path is seen as one and the message quotes what the file says. Both
  // what the text means (from the model's folder) and what would be opened (the name as
  // given, from the working directory) must lie inside the folder.
  bool allowed(const char* file) const {
    if (allow_external_ || std::filesystem::path(file) == model_) return true;
    std::string reference = file;
    const std::string prefix = model_.parent_path().empty() ? "" : model_.parent_path().string() + "/";
    if (!prefix.empty() && reference.rfind(prefix, 0) == 0) reference.erase(0, prefix.size());
    const std::filesystem::path meant =
        std::filesystem::path(reference).is_absolute() ? std::filesystem::path(reference) : folder_ / reference;
    std::error_code ec;
    const std::filesystem::path opened = std::filesystem::absolute(file, ec);
    const bool meant_inside = inside_folder(folder_, meant);
    if (meant_inside && !ec && inside_folder(folder_, opened)) return true;
    if (refused_.empty()) {
      refused_ = reference;
      refused_path_ = meant_inside ? opened : meant;
    }
    return false;
  }
  std::filesystem::path model_, folder_;
  bool allow_external_;
  mutable std::string refused_;
  mutable std::filesystem::path refused_path_;
};

// assimp's own words for a failure, in the user's: what is wrong with the file.
std::string user_terms(const std::filesystem::path& file, const std::string& assimp_error) {
  const std::string ext = lower_extension(file);
  const auto has = [&](const char* s) { return assimp_error.find(s) != std::string::npos; };
  if (has("bad_alloc")) throw std::bad_alloc();  // the child's budget: read_isolated says so
  if (has("No meshes remaining") || has("FindInvalidDataProcess") || has("invalid primitive type"))
    return "holds no usable triangles: every mesh has invalid data (non-finite coordinates, indices past the end, "
           "or faces that are not polygons)";
  if (has("No suitable reader found"))
    return ext == ".gltf" ? "its content is not glTF's JSON (cut short or corrupt?)"
                          : "no reader accepts its content: it is cut short, corrupt, or not the format its extension says";
  if (ext == ".3mf" && has("Failed to open file")) return "is not a readable 3MF archive (truncated or corrupt zip)";
  if (ext == ".3mf" && assimp_error.find_first_not_of(" \t\r\n") == std::string::npos)
    return "is a 3MF archive with no 3D model the reader can use";
  if (has("has no faces"))
    return "holds no usable faces: their vertex indices are out of range, or it has none (" + assimp_error + ")";
  if (has("Unable to open file") || has("Failed to open file")) return "cannot be opened: " + assimp_error;
  if (assimp_error.find_first_not_of(" \t\r\n") == std::string::npos) return "cannot be read (the reader gave no reason)";
  return "cannot be read: " + assimp_error;
}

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

// How many of the mesh's normals are zero-length or not finite: none can be shaded with.
std::size_t unusable_normals(const geom::TriangleMesh& m) {
  std::size_t bad = 0;
  for (const glm::vec3& n : m.normals)
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z) || (n.x == 0 && n.y == 0 && n.z == 0)) ++bad;
  return bad;
}

}  // namespace

namespace {

// What the assimp read in the child sends back: the meshes and how many triangles it dropped.
struct AssimpMeshes {
  std::vector<geom::TriangleMesh> meshes;
  std::size_t degenerate = 0;
};

// The meshes as the child sends them back.
std::string encode(const AssimpMeshes& a) {
  using bytes::put;
  using bytes::put_vector;
  std::string out;
  std::size_t size = 16;
  for (const geom::TriangleMesh& m : a.meshes) size += 64 + m.positions.size() * 24 + m.indices.size() * 4;
  out.reserve(size);
  put<std::uint64_t>(out, a.degenerate);
  put<std::uint64_t>(out, a.meshes.size());
  for (const geom::TriangleMesh& m : a.meshes) {
    put_vector(out, m.positions);
    put_vector(out, m.normals);
    put_vector(out, m.indices);
    put<std::uint8_t>(out, m.colour ? 1 : 0);
    put(out, m.colour.value_or(glm::vec3(0)));
  }
  return out;
}

AssimpMeshes decode(const std::filesystem::path& file, const std::string& bytes) {
  bytes::Reader d(file, bytes);
  AssimpMeshes a;
  a.degenerate = d.get<std::uint64_t>();
  const auto count = d.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < count; ++i) {
    geom::TriangleMesh m;
    m.positions = d.get_vector<glm::vec3>();
    m.normals = d.get_vector<glm::vec3>();
    m.indices = d.get_vector<std::uint32_t>();
    const bool has_colour = d.get<std::uint8_t>() != 0;
    const auto colour = d.get<glm::vec3>();
    if (has_colour) m.colour = colour;
    a.meshes.push_back(std::move(m));
  }
  return a;
}

// The assimp part of the import, run in the reader's child process: the file's meshes under
// their nodes' transforms, triangulated, points and lines dropped. No welding or normals here
// (they are ours, and cheaper done where the result is needed).
AssimpMeshes read_with_assimp(const std::filesystem::path& file, const ReadPolicy& policy, ChildReport& report) {
  AssimpErrors& errors = AssimpErrors::instance();
  errors.messages.clear();
  Assimp::Importer importer;
  auto* io_system = new FolderIoSystem(file, policy.allow_external_files);  // the importer owns it
  importer.SetIOHandler(io_system);
  // Reading takes most of the time; welding and normals the last tenth.
  struct Progress : Assimp::ProgressHandler {
    ChildReport* report = nullptr;
    bool Update(float fraction) override {
      if (fraction >= 0) report->progress(0.9 * std::min(fraction, 1.0f));
      return true;  // never cancel
    }
  };
  auto* handler = new Progress;  // the importer owns and deletes it
  handler->report = &report;
  importer.SetProgressHandler(handler);
  // Points and lines are removed rather than kept as degenerate triangles.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // No aiProcess_JoinIdenticalVertices: it takes most of the load time of a large STL, and
  // geom::weld_vertices does the same in a fraction of it.
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_FindInvalidData);
  if (!io_system->refused().empty())
    throw IoError(file, "refers to '" + io_system->refused() + "', outside the model's folder (" +
                            link_note(io_system->refused_path()) + "give --allow-external-files to read it)");
  if (!scene || !scene->mRootNode) {
    for (const std::string& m : errors.messages)
      if (m.find("INF/NAN") != std::string::npos)
        throw IoError(file, "non-finite coordinates (NaN or infinity): " + m);
    throw IoError(file, user_terms(file, importer.GetErrorString()));
  }
  // assimp drops a mesh's normals when one is zero-length or not finite: said in our words
  // (once), the normals being computed from the faces instead.
  bool normals_said = false;
  for (const std::string& m : errors.messages) {
    if (m.find("mesh normals") == std::string::npos) {
      report.warning("the reader recovered from: " + m);
    } else if (!normals_said) {
      report.warning("some of its normals are zero-length or not finite: normals computed from the faces instead");
      normals_said = true;
    }
  }
  AssimpMeshes out;
  collect(file, *scene, *scene->mRootNode, aiMatrix4x4(), out.meshes, out.degenerate);
  return out;
}

// assimp's in-memory form of a mesh takes a few times the file's bytes (a PLY's element
// tree, a zipped 3MF's inflated XML: at most about a hundred times), so a small file whose
// counts lie fails at the first allocation past that, not after gigabytes.
constexpr double kMaxMemoryPerFileByte = 100;

}  // namespace

std::vector<geom::TriangleMesh> import_meshes(const std::filesystem::path& file, const MeshImportOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw IoError(file, "no such file");
  if (std::filesystem::is_directory(file, ec)) throw IoError(file, "is a directory");
  if (std::filesystem::file_size(file, ec) == 0 && !ec) throw IoError(file, "is empty");
  // assimp's PLY reader crashes on a file cut short and allocates what any header claims: a
  // PLY is walked first and refused in the user's terms.
  check_ply(file, options.policy);
  if (lower_extension(file) == ".stl")
    if (const auto triangles = binary_stl_triangles(file)) {
      std::vector<geom::TriangleMesh> meshes;  // (a braced list would copy the mesh)
      meshes.push_back(import_binary_stl(file, *triangles, options));
      return meshes;
    }
  check_mesh_header(file, options.policy);
  AssimpMeshes read = decode(
      file, read_isolated(
                file, "assimp", isolation_limits(file, options.policy, kMaxMemoryPerFileByte),
                [&](ChildReport& report) { return encode(read_with_assimp(file, options.policy, report)); },
                {options.progress, options.warning}));
  std::vector<geom::TriangleMesh>& meshes = read.meshes;
  std::erase_if(meshes, [](const geom::TriangleMesh& m) { return m.indices.empty(); });
  if (meshes.empty())
    throw IoError(file, read.degenerate > 0 ? "no triangles (all " + std::to_string(read.degenerate) + " are degenerate)"
                                            : std::string("has no triangles"));
  if (read.degenerate > 0 && options.warning) options.warning(degenerate_warning(read.degenerate));
  // An STL's normals are its facets' (every corner of a facet has the facet's normal):
  // they would keep every triangle apart. Smooth normals with creases are computed instead.
  const std::string ext = lower_extension(file);
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    geom::TriangleMesh& m = meshes[i];
    if (options.progress) options.progress(0.9 + 0.1 * static_cast<double>(i) / static_cast<double>(meshes.size()));
    if (ext == ".stl") m.normals.clear();
    if (m.normals.size() != m.positions.size()) {
      m.normals.clear();
    } else if (const std::size_t bad = unusable_normals(m); bad > 0) {  // said, then computed from the faces
      if (options.warning)
        options.warning(std::to_string(bad) + " of its " + std::to_string(m.normals.size()) +
                        " normals are zero-length or not finite: normals computed from the faces instead");
      m.normals.clear();
    }
    // assimp keeps faces whose corners lie past a mesh's vertices: named before anything reads them.
    for (std::size_t k = 0; k < m.indices.size(); ++k)
      if (m.indices[k] >= m.positions.size())
        throw IoError(file, "face " + std::to_string(k / 3) + " names vertex " + std::to_string(m.indices[k]) +
                                ", the mesh has " + std::to_string(m.positions.size()));
    geom::weld_vertices(m);
    finish_mesh(file, m, options.crease);
  }
  if (options.progress) options.progress(1.0);
  return std::move(meshes);
}

}  // namespace cs::io
