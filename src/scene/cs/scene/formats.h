#pragma once
// The format registry: every file kind cycleshade reads, with its extensions and, where the
// format has them, its magic bytes. identify() picks the reader once per file, from what
// the file is: a file whose extension lies is refused with both names. Adding a format is
// one entry in formats.cpp (and its reader in load_scene.cpp).
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace cs::scene {

// Which reader takes the file.
enum class Reader {
  Mesh,          // assimp (io::import_meshes)
  Cad,           // Open CASCADE (cad::CadModel)
  VtkSurface,    // VTK PolyData (ugrid::read_surface_with_vectors)
  Grid,          // a regular grid (.vti, legacy STRUCTURED_POINTS, NRRD): a volume or a field
  Nifti,         // NIfTI-1/2 (a volume)
  Unstructured,  // VTK unstructured grid (a field)
  Collection,    // ParaView .pvd time series (a field)
};

// Bytes a file of a format begins with, at an offset (NIfTI-1's sit at 344).
struct Magic {
  Magic(const char* b) : bytes(b) {}  // NOLINT(google-explicit-constructor): the table lists them as text
  Magic(std::string b, std::size_t at) : bytes(std::move(b)), offset(at) {}
  std::string bytes;
  std::size_t offset = 0;
};

struct Format {
  std::string name;  // as messages say it: "STEP", "binary glTF"
  Reader reader;
  std::vector<std::string> extensions;  // lower case, with the dot
  // Each what the file may begin with (after leading white space for text formats); empty:
  // the format has none and its extension decides.
  std::vector<Magic> magic;
  bool text = false;  // leading white space before the magic is allowed
};

// Every registered format.
[[nodiscard]] const std::vector<Format>& formats();
// The registered format of this extension (".step"), or null.
[[nodiscard]] const Format* format_of_extension(const std::string& lower_extension);

// The format of an existing file: its extension's, checked against its first bytes.
// Throws io::IoError naming the file: no such file, a directory, empty, an extension we do
// not read (listing those we do), or content of another format than the extension says
// ("not a BREP file: its content is STEP (rename it .step)").
[[nodiscard]] const Format& identify(const std::filesystem::path& file);

// The registered format of a file's name (".nii.gz" counts as one extension), or null.
[[nodiscard]] const Format* format_of_file_name(const std::filesystem::path& file);

// The extensions we read, for messages: ".obj, .stl, ...".
[[nodiscard]] std::string known_extensions();

}  // namespace cs::scene
