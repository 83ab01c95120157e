#include "cs/scene/formats.h"

#include <boost/algorithm/string/predicate.hpp>
#include <algorithm>
#include <fstream>
#include <system_error>

#include <cs/io/file_extension.h>
#include <cs/io/io_error.h>

namespace cs::scene {
namespace fs = std::filesystem;
namespace {

std::vector<Format> make_registry() {
  using R = Reader;
  return {
      // Meshes through assimp. PLY, binary glTF and 3MF (a zip) begin with their magic;
      // STL (binary STL has none), OBJ, OFF and the rest are told by their extension.
      {"PLY", R::Mesh, {".ply"}, {{"ply\n"}, {"ply\r\n"}}},
      {"binary glTF", R::Mesh, {".glb"}, {"glTF"}},
      {"3MF", R::Mesh, {".3mf"}, {"PK\x03\x04"}},
      {"STL", R::Mesh, {".stl"}, {}},
      {"OBJ", R::Mesh, {".obj"}, {}},
      {"OFF", R::Mesh, {".off"}, {}},
      {"glTF", R::Mesh, {".gltf"}, {"{"}, true},
      {"Collada", R::Mesh, {".dae"}, {"<"}, true},
      {"FBX", R::Mesh, {".fbx"}, {}},
      {"3DS", R::Mesh, {".3ds"}, {}},
      {"X3D", R::Mesh, {".x3d"}, {"<"}, true},
      {"AMF", R::Mesh, {".amf"}, {"<"}, true},
      // CAD parts through Open CASCADE.
      {"STEP", R::Cad, {".step", ".stp"}, {"ISO-10303-21;"}, true},
      {"IGES", R::Cad, {".iges", ".igs"}, {}},
      {"BREP", R::Cad, {".brep", ".brp"}, {{"DBRep_DrawableShape"}, {"CASCADE Topology"}, {"Open CASCADE Topology"}}, true},
      // VTK: XML files say their type after the magic (checked by their readers); legacy
      // .vtk files say their dataset, which decides their reader (load_scene.cpp).
      {"VTK PolyData", R::VtkSurface, {".vtp"}, {"<"}, true},
      {"VTK ImageData", R::Grid, {".vti"}, {"<"}, true},
      {"VTK unstructured grid", R::Unstructured, {".vtu"}, {"<"}, true},
      {"legacy VTK", R::Grid, {".vtk"}, {"# vtk DataFile"}, true},
      {"ParaView collection", R::Collection, {".pvd"}, {"<"}, true},
      {"NRRD", R::Grid, {".nrrd", ".nhdr"}, {"NRRD"}},
      // NIfTI-1 says "n+1" at byte 344, NIfTI-2 "n+2" at byte 4.
      {"NIfTI", R::Nifti, {".nii"}, {{std::string("n+1\0", 4), 344}, {std::string("n+2\0", 4), 4}}},
      {"gzipped NIfTI", R::Nifti, {".nii.gz"}, {"\x1f\x8b"}},
  };
}

// Formats we do not read, by their magic, so a PNG called .stl says what it is.
struct Foreign {
  const char* name;
  std::string magic;
};
const Foreign kForeign[] = {
    {"a PNG image", "\x89PNG"}, {"a JPEG image", "\xff\xd8\xff"}, {"a PDF document", "%PDF"},
    {"a zip archive", "PK\x03\x04"}, {"a gzip archive", "\x1f\x8b"}, {"an HTML page", "<!DOCTYPE html"},
};

std::string extension_of(const fs::path& file) {
  if (boost::algorithm::iends_with(file.filename().string(), ".nii.gz")) return ".nii.gz";
  return io::lower_extension(file);
}

std::string head_of(const fs::path& file, std::size_t bytes) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw io::IoError(file, "cannot be opened for reading");
  std::string s(bytes, '\0');
  in.read(s.data(), static_cast<std::streamsize>(s.size()));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

bool begins_with(const Format& f, const std::string& head) {
  return std::any_of(f.magic.begin(), f.magic.end(), [&](const Magic& m) {
    std::size_t at = m.offset;
    if (f.text) {
      if (head.compare(0, 3, "\xef\xbb\xbf") == 0) at = 3;  // a UTF-8 byte order mark
      while (at < head.size() && std::isspace(static_cast<unsigned char>(head[at]))) ++at;
    }
    return head.size() >= at + m.bytes.size() && head.compare(at, m.bytes.size(), m.bytes) == 0;
  });
}

// Magic that only one format has (not the XML '<' or the JSON '{' many share).
// (3MF's is any zip archive's.)
bool distinctive(const Format& f) {
  return !f.magic.empty() && f.magic.front().bytes.size() >= 3 && f.magic.front().bytes != "PK\x03\x04";
}

}  // namespace

const std::vector<Format>& formats() {
  static const std::vector<Format> registry = make_registry();
  return registry;
}

const Format* format_of_extension(const std::string& ext) {
  for (const Format& f : formats())
    if (std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end()) return &f;
  return nullptr;
}

const Format* format_of_file_name(const fs::path& file) { return format_of_extension(extension_of(file)); }

std::string known_extensions() {
  std::string s;
  for (const Format& f : formats())
    for (const std::string& e : f.extensions) s += (s.empty() ? "" : ", ") + e;
  return s;
}

const Format& identify(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw io::IoError(file, "no such file");
  if (fs::is_directory(file, ec)) throw io::IoError(file, "is a directory");
  const std::string ext = extension_of(file);
  const Format* named = format_of_file_name(file);
  if (!named)
    throw io::IoError(file, (ext.empty() ? std::string("has no extension") : "'" + ext + "' is not a format cycleshade reads") +
                                " (it reads " + known_extensions() + ")");
  if (fs::file_size(file, ec) == 0) throw io::IoError(file, "is empty");
  const std::string head = head_of(file, 512);
  if (begins_with(*named, head)) return *named;
  // Another format's magic: the extension lies.
  for (const Format& f : formats())
    if (&f != named && distinctive(f) && begins_with(f, head))
      throw io::IoError(file, "not a " + named->name + " file: its content is " + f.name + " (rename it " +
                                  f.extensions.front() + ")");
  for (const Foreign& f : kForeign)
    if (head.compare(0, f.magic.size(), f.magic) == 0 && !(f.magic == "PK\x03\x04" && ext == ".3mf") &&
        !(f.magic == "\x1f\x8b" && ext == ".nii.gz"))
      throw io::IoError(file, std::string("not a ") + named->name + " file: it is " + f.name);
  if (!named->magic.empty()) {
    const std::string& first = named->magic.front().bytes;
    const std::string expected = first.substr(0, first.find_first_of("\r\n"));
    const bool printable = named->magic.front().offset == 0 && std::all_of(expected.begin(), expected.end(), [](char c) { return std::isprint(static_cast<unsigned char>(c)); });
    throw io::IoError(file, "not a " + named->name + " file" +
                                (printable ? " (it does not begin with '" + expected + "')" : std::string(" (its first bytes are not the format's)")));
  }
  return *named;
}

}  // namespace cs::scene
