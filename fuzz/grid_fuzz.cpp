// Any bytes as a grid file (the first byte picks the format: VTK legacy, VTK XML ImageData or
// NRRD): a field whose samples match its dimensions, or an IoError; never a crash, a hang or
// an allocation the file's size does not justify.
#include <cs/io/field_file.h>
#include <cs/io/io_error.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>

#include "fuzz_target.h"

namespace {
constexpr std::array<const char*, 3> kExtensions{".vtk", ".vti", ".nrrd"};

std::filesystem::path scratch(const char* extension) {
  return std::filesystem::temp_directory_path() / ("cs-grid-fuzz-" + std::to_string(::getpid()) + extension);
}

std::string with_format(std::size_t format, const std::string& bytes) { return std::string(1, static_cast<char>(format)) + bytes; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto file = scratch(kExtensions[data[0] % kExtensions.size()]);
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  try {
    const cs::io::GridData grid = cs::io::read_grid(file);
    if (grid.vectors() && grid.dims.x > 1 && grid.dims.y > 1 && grid.dims.z > 1) {
      const cs::flow::GridField g = cs::io::grid_vector_field(grid, file);
      (void)g.at(g.domain().centre(), 0);
    }
  } catch (const cs::io::IoError&) {
  } catch (const std::invalid_argument&) {
  }
  std::filesystem::remove(file);
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  std::string ascii = "# vtk DataFile Version 3.0\nseed\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                      "ORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 8\nVECTORS U float\n";
  for (int i = 0; i < 8; ++i) ascii += "1 0 0\n";
  ascii += "SCALARS mask unsigned_char 1\nLOOKUP_TABLE default\n1 1 1 1 1 1 1 0\n";
  std::string binary = "# vtk DataFile Version 3.0\nseed\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                       "POINT_DATA 8\nVECTORS U float\n";
  for (int i = 0; i < 8; ++i) binary += std::string("\x3f\x80\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00", 12);
  std::string rectilinear = "# vtk DataFile Version 3.0\nseed\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 2 2 2\n"
                            "X_COORDINATES 2 float\n0 1\nY_COORDINATES 2 float\n0 2\nZ_COORDINATES 2 float\n0 3\n"
                            "POINT_DATA 8\nVECTORS U float\n";
  for (int i = 0; i < 8; ++i) rectilinear += "0 1 0\n";
  std::string vti = R"(<VTKFile type="ImageData" version="1.0" byte_order="LittleEndian" header_type="UInt32">
<ImageData WholeExtent="0 1 0 1 0 1" Origin="0 0 0" Spacing="1 1 1"><Piece Extent="0 1 0 1 0 1">
<PointData Vectors="U"><DataArray type="Float32" Name="U" NumberOfComponents="3" format="ascii">)";
  for (int i = 0; i < 8; ++i) vti += "1 0 0 ";
  vti += R"(</DataArray><DataArray type="UInt8" Name="mask" format="binary">CAAAAAEBAQEBAQEB</DataArray>
</PointData></Piece></ImageData></VTKFile>)";
  // Appended raw, uncompressed: a UInt32 byte count (96), then 8 little-endian vectors.
  std::string appended = R"(<VTKFile type="ImageData" version="1.0" byte_order="LittleEndian" header_type="UInt32">
<ImageData WholeExtent="0 1 0 1 0 1" Origin="0 0 0" Spacing="1 1 1"><Piece Extent="0 1 0 1 0 1">
<PointData Vectors="U"><DataArray type="Float32" Name="U" NumberOfComponents="3" format="appended" offset="0"/>
</PointData></Piece></ImageData><AppendedData encoding="raw">_)";
  appended += std::string("\x60\x00\x00\x00", 4);
  for (int i = 0; i < 8; ++i) appended += std::string("\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00", 12);
  appended += "</AppendedData></VTKFile>";
  std::string nrrd = "NRRD0004\ntype: float\ndimension: 4\nsizes: 3 2 2 2\nkinds: vector domain domain domain\n"
                     "spacings: NaN 1 1 1\nencoding: ascii\n\n";
  for (int i = 0; i < 8; ++i) nrrd += "1 0 0\n";
  return {with_format(0, ascii), with_format(0, binary), with_format(0, rectilinear), with_format(1, vti),
          with_format(1, appended), with_format(2, nrrd)};
}
