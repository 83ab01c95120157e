// Volumes from NIfTI files written here with libnifti: the sform (else qform) puts the
// volume where it belongs in world space, scaling applies, and broken files are named.
#include <cs/io/grid_data.h>
#include <cs/io/io_error.h>
#include <cs/io/volume_file.h>
#include <gtest/gtest.h>
#include <nifti2_io.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "support/temp_dir.h"

namespace cs::io {
namespace {
namespace fs = std::filesystem;

constexpr int kNx = 20, kNy = 16, kNz = 12;

// A float32 volume: the distance from voxel (i, j, k) to voxel (7, 5, 4) in voxel units.
nifti_image* distance_volume(int datatype = DT_FLOAT32) {
  const int64_t dims[8] = {3, kNx, kNy, kNz, 1, 1, 1, 1};
  nifti_image* n = nifti_make_new_nim(dims, datatype, 1);
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) {
        const double d = std::sqrt((i - 7.0) * (i - 7.0) + (j - 5.0) * (j - 5.0) + (k - 4.0) * (k - 4.0));
        const std::size_t at = (static_cast<std::size_t>(k) * kNy + j) * kNx + i;
        if (datatype == DT_FLOAT32) static_cast<float*>(n->data)[at] = static_cast<float>(d);
        if (datatype == DT_INT16) static_cast<std::int16_t*>(n->data)[at] = static_cast<std::int16_t>(std::lround(10 * d));
      }
  return n;
}

fs::path write(nifti_image* n, const fs::path& file) {
  nifti_set_filenames(n, file.c_str(), 0, 1);
  nifti_image_write(n);
  nifti_image_free(n);
  return file;
}

std::string error_of(const fs::path& file) {
  try {
    (void)read_volume(file);
  } catch (const IoError& e) {
    return e.what();
  }
  return "no error";
}

TEST(VolumeFile, TheSformPutsTheVolumeInWorldSpace) {
  const fs::path dir = test::temp_dir();
  nifti_image* n = distance_volume();
  // 30 degrees about z, voxels 1.5 x 1 x 2 mm, the first voxel at (10, -20, 5).
  const double c = std::cos(core::radians(30)), s = std::sin(core::radians(30));
  const double m[3][4] = {{1.5 * c, -1 * s, 0, 10}, {1.5 * s, 1 * c, 0, -20}, {0, 0, 2, 5}};
  n->sform_code = NIFTI_XFORM_SCANNER_ANAT;
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 4; ++col) n->sto_xyz.m[r][col] = m[r][col];
  n->sto_xyz.m[3][3] = 1;
  const fs::path file = write(n, dir / "brain.nii.gz");
  const geom::ScalarVolume v = read_volume(file);
  EXPECT_EQ(v.dims(), glm::ivec3(kNx, kNy, kNz));
  // Voxel (7, 5, 4), the minimum, lands at M (7, 5, 4, 1).
  const core::Vec3 world(v.index_to_world() * glm::dvec4(7, 5, 4, 1));
  EXPECT_LT(glm::length(world - core::Vec3{10 + 1.5 * c * 7 - s * 5, -20 + 1.5 * s * 7 + c * 5, 5 + 2 * 4}), 1e-5);
  EXPECT_NEAR(*v.at_index({7, 5, 4}), 0.0, 1e-6);
  EXPECT_NEAR(*v.at_index({9, 5, 4}), 2.0, 1e-6);
  EXPECT_NEAR(v.range().second, std::sqrt(12.0 * 12 + 10 * 10 + 7 * 7), 1e-4);
}

TEST(VolumeFile, WithoutAnSformTheQformAndThenTheVoxelSizes) {
  const fs::path dir = test::temp_dir();
  nifti_image* n = distance_volume();
  // qform: 90 degrees about z (quaternion b = c = 0, d = sin 45), voxels 2 mm, offset (1, 2, 3).
  n->qform_code = NIFTI_XFORM_SCANNER_ANAT;
  n->sform_code = 0;
  n->quatern_b = 0, n->quatern_c = 0, n->quatern_d = std::sqrt(0.5);
  n->qoffset_x = 1, n->qoffset_y = 2, n->qoffset_z = 3;
  n->dx = n->dy = n->dz = 2;
  n->pixdim[1] = n->pixdim[2] = n->pixdim[3] = 2;
  n->qfac = 1;
  const geom::ScalarVolume q = read_volume(write(n, dir / "q.nii"));
  // Index x runs along world y: voxel (1, 0, 0) sits 2 mm up y from the offset.
  const core::Vec3 w(q.index_to_world() * glm::dvec4(1, 0, 0, 1));
  EXPECT_LT(glm::length(w - core::Vec3{1, 4, 3}), 1e-6);
  // No transform at all: voxel sizes from the origin.
  nifti_image* plain = distance_volume();
  plain->qform_code = plain->sform_code = 0;
  plain->dx = plain->pixdim[1] = 0.5;
  const geom::ScalarVolume p = read_volume(write(plain, dir / "p.nii"));
  EXPECT_LT(glm::length(core::Vec3(p.index_to_world() * glm::dvec4(4, 0, 0, 1)) - core::Vec3{2, 0, 0}), 1e-9);
}

TEST(VolumeFile, IntegersAreScaledBySlopeAndIntercept) {
  const fs::path dir = test::temp_dir();
  nifti_image* n = distance_volume(DT_INT16);  // 10 x the distance, rounded
  n->scl_slope = 0.1f;
  n->scl_inter = 100;
  const geom::ScalarVolume v = read_volume(write(n, dir / "ct.nii.gz"));
  EXPECT_NEAR(*v.at_index({7, 5, 4}), 100.0, 1e-4);
  EXPECT_NEAR(*v.at_index({10, 5, 4}), 103.0, 1e-4);
}

TEST(VolumeFile, BrokenFilesAreNamedInOneLine) {
  const fs::path dir = test::temp_dir();
  const fs::path good = write(distance_volume(), dir / "good.nii");
  std::string bytes = read_file_bytes(good);
  // Cut short: the header is whole, the data is not.
  std::ofstream(dir / "cut.nii", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_NE(error_of(dir / "cut.nii").find("cut.nii: ends before its data does"), std::string::npos) << error_of(dir / "cut.nii");
  // A gzip file cut short.
  const std::string gz = read_file_bytes(write(distance_volume(), dir / "g.nii.gz"));
  std::ofstream(dir / "cut.nii.gz", std::ios::binary) << gz.substr(0, gz.size() / 2);
  EXPECT_NE(error_of(dir / "cut.nii.gz").find("cut.nii.gz:"), std::string::npos);
  EXPECT_NE(error_of(dir / "cut.nii.gz"), "no error");
  // A dimension of 0 (dim[1] at byte 42 of a NIfTI-1 header, little-endian).
  std::string zero = bytes;
  zero[42] = 0, zero[43] = 0;
  std::ofstream(dir / "zero.nii", std::ios::binary) << zero;
  EXPECT_NE(error_of(dir / "zero.nii").find("zero.nii:"), std::string::npos);
  EXPECT_NE(error_of(dir / "zero.nii"), "no error");
  // An unknown datatype (complex numbers).
  const int64_t dims[8] = {3, 4, 4, 4, 1, 1, 1, 1};
  EXPECT_NE(error_of(write(nifti_make_new_nim(dims, DT_COMPLEX64, 1), dir / "complex.nii")).find("not a scalar type"),
            std::string::npos);
  // NaNs.
  nifti_image* nan = distance_volume();
  static_cast<float*>(nan->data)[17] = NAN;
  EXPECT_NE(error_of(write(nan, dir / "nan.nii")).find("1 voxels are NaN or infinite"), std::string::npos);
  std::ofstream(dir / "text.nii") << "not a nifti file at all";
  EXPECT_NE(error_of(dir / "text.nii").find("not a readable NIfTI file"), std::string::npos);
  for (const char* f : {"cut.nii", "zero.nii", "complex.nii", "nan.nii", "text.nii"}) {
    const std::string e = error_of(dir / f);
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 0) << f;
  }
}

}  // namespace
}  // namespace cs::io
