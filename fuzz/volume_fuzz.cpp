// Any bytes as a NIfTI volume (.nii, or gzip-compressed .nii.gz by the first byte): a
// volume, or an IoError naming the file; never a crash, a hang or a huge allocation.
#include <cs/io/io_error.h>
#include <cs/io/volume_file.h>
#include <nifti2_io.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz_target.h"

namespace {
std::filesystem::path scratch(const char* extension) {
  return std::filesystem::temp_directory_path() / ("cs-volume-fuzz-" + std::to_string(::getpid()) + extension);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto file = scratch(data[0] % 2 ? ".nii.gz" : ".nii");
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  try {
    const cs::geom::ScalarVolume v = cs::io::read_volume(file);
    (void)v.at_index({0.5, 0.5, 0.5});
  } catch (const cs::io::IoError&) {
  }
  std::filesystem::remove(file);
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  // Small volumes written by libnifti itself, plain and compressed.
  std::vector<std::string> seeds;
  for (const char* ext : {".nii", ".nii.gz"}) {
    const int64_t dims[8] = {3, 3, 3, 2, 1, 1, 1, 1};
    nifti_image* n = nifti_make_new_nim(dims, DT_INT16, 1);
    n->sform_code = 1;
    n->sto_xyz.m[0][0] = n->sto_xyz.m[1][1] = n->sto_xyz.m[2][2] = n->sto_xyz.m[3][3] = 1;
    for (int i = 0; i < 18; ++i) static_cast<std::int16_t*>(n->data)[i] = static_cast<std::int16_t>(i * 7);
    const auto file = scratch(ext);
    nifti_set_filenames(n, file.c_str(), 0, 1);
    nifti_image_write(n);
    nifti_image_free(n);
    std::ifstream in(file, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    seeds.push_back(std::string(1, ext[4] == '.' ? '\1' : '\0') + bytes.str());
    std::filesystem::remove(file);
  }
  return seeds;
}
