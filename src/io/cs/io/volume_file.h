#pragma once
// Scalar volumes from files: NIfTI-1 and NIfTI-2 (.nii, .nii.gz) through libnifti, and the
// grid formats of grid_data.h (.vti, .vtk structured points, .nrrd, .nhdr) by their first
// one-component point array.
//
// NIfTI: every scalar datatype nifti reads (8 to 64-bit integers, float32/64), scaled by
// scl_slope and scl_inter where the slope is set; the world transform is the sform where
// its code is set, else the qform, else the voxel sizes alone; a 4D file gives its first
// volume (a note says so).
#include <filesystem>
#include <functional>
#include <string>

#include <cs/geom/scalar_volume.h>

#include "cs/io/read_policy.h"

namespace cs::io {

// `note`: told about what was read in a way the user may not expect (may be empty). Throws
// IoError naming the file and the problem (truncated, a dimension of 0, an unknown
// datatype, data shorter than the dimensions, NaNs in the data, a singular transform).
// `policy`: NIfTI's header is read alone first, and dims x bytes per voxel held against the
// file's size (uncompressed; gzip: 1100 times it) and the memory budget before the data is
// ("ends before its data does (truncated?): header claims 512x512x400 voxels of 2 bytes
// (200.0 MiB); the file has room for 1.2 MiB"); the grid formats as read_grid says.
[[nodiscard]] geom::ScalarVolume read_volume(const std::filesystem::path& file,
                                             const std::function<void(const std::string&)>& note = {},
                                             const ReadPolicy& policy = {});
// Raw samples with their layout given by the caller (the command line's --raw).
struct RawLayout {
  glm::ivec3 dims{0};
  std::string type = "uint8";  // int8 uint8 int16 uint16 int32 uint32 float32 float64
  core::Vec3 spacing{1}, origin{0};
  bool big_endian = false;
  std::size_t offset = 0;  // header bytes to skip
};
// Throws IoError naming the file for a file of another size than the layout needs, for
// spacing that is not positive, and for a layout over policy.memory_budget (the file's bytes
// and the floats), all before the data is read.
[[nodiscard]] geom::ScalarVolume read_raw_volume(const std::filesystem::path& file, const RawLayout& layout,
                                                 const ReadPolicy& policy = {});

// .nii, .nii.gz, .vti, .nrrd, .nhdr (and .vtk: check the dataset first).
[[nodiscard]] bool is_volume_file(const std::filesystem::path& file);

}  // namespace cs::io
