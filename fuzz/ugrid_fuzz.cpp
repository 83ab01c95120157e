// Any bytes as an unstructured grid (VTK XML .vtu, or legacy .vtk by the first byte), read
// through VTK: a field, or an IoError naming the file; never a crash or a hang.
#include <cs/io/io_error.h>
#include <cs/ugrid/unstructured_field.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto file = std::filesystem::temp_directory_path() /
                    ("cs-ugrid-fuzz-" + std::to_string(::getpid()) + (data[0] % 2 ? ".vtk" : ".vtu"));
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  try {
    const auto f = cs::ugrid::UnstructuredField::read(file);
    (void)f->at(f->domain().centre(), 0);
  } catch (const cs::io::IoError&) {
  }
  std::filesystem::remove(file);
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  const std::string vtu = R"(<VTKFile type="UnstructuredGrid" version="0.1"><UnstructuredGrid><Piece NumberOfPoints="5" NumberOfCells="2">
<PointData Vectors="U"><DataArray type="Float32" Name="U" NumberOfComponents="3" format="ascii">1 0 0 1 0 0 1 0 0 1 0 0 1 0 0</DataArray></PointData>
<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0 0 0 1 1 1 1</DataArray></Points>
<Cells><DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3 1 2 3 4</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">4 8</DataArray><DataArray type="UInt8" Name="types" format="ascii">10 10</DataArray></Cells>
</Piece></UnstructuredGrid></VTKFile>)";
  const std::string legacy = "# vtk DataFile Version 3.0\nseed\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                             "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"
                             "POINT_DATA 4\nVECTORS U float\n1 0 0 1 0 0 1 0 0 1 0 0\n";
  return {std::string(1, '\0') + vtu, std::string(1, '\1') + legacy};
}
