#include <cs/io/atomic_write.h>
#include <cs/io/image_writers.h>
#include <cs/io/io_error.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/temp_dir.h"

namespace cs::io {
namespace {
namespace fs = std::filesystem;

TEST(Npy, RoundTripsShapeAndValues) {
  const fs::path file = test::temp_dir() / "a.npy";
  std::vector<float> data(2 * 3 * 4);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = 0.25f * static_cast<float>(i) - 1.0f;
  write_npy(file, 3, 2, 4, data);
  const NpyArray a = read_npy(file);
  EXPECT_EQ(a.shape, (std::vector<std::size_t>{2, 3, 4}));
  EXPECT_EQ(a.data, data);
  // NumPy requires the data to start at a multiple of 64 bytes.
  EXPECT_EQ((fs::file_size(file) - data.size() * 4) % 64, 0u);
}

TEST(Npy, TruncatedFileIsReportedWithItsName) {
  const fs::path file = test::temp_dir() / "t.npy";
  write_npy(file, 4, 4, 1, std::vector<float>(16, 1.0f));
  fs::resize_file(file, fs::file_size(file) - 8);
  try {
    (void)read_npy(file);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("t.npy"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos);
  }
}

TEST(Png, RoundTripsWithinQuantisation) {
  const fs::path file = test::temp_dir() / "a.png";
  std::vector<float> rgb;
  for (int i = 0; i < 5 * 7; ++i) {
    const float f = static_cast<float>(i) / 35.0f;
    rgb.insert(rgb.end(), {f, 1.0f - f, 0.5f});
  }
  write_png(file, 5, 7, rgb);
  const RgbImage img = read_png(file);
  ASSERT_EQ(img.width, 5);
  ASSERT_EQ(img.height, 7);
  for (std::size_t i = 0; i < rgb.size(); ++i) EXPECT_NEAR(img.rgb[i], rgb[i], 0.5f / 255 + 1e-6f);
}

TEST(Png, ClampsOutOfRangeAndNonFiniteValues) {
  const fs::path file = test::temp_dir() / "c.png";
  write_png(file, 1, 1, std::vector<float>{2.0f, -1.0f, NAN});
  const RgbImage img = read_png(file);
  EXPECT_EQ(img.rgb, (std::vector<float>{1.0f, 0.0f, 0.0f}));
}

TEST(AtomicWrite, FailedWriteLeavesTargetUntouchedAndNoTemporary) {
  const fs::path dir = test::temp_dir();
  const fs::path file = dir / "keep.txt";
  std::ofstream(file) << "old";
  EXPECT_THROW(write_atomically(file, [](const fs::path& tmp) {
                 std::ofstream(tmp) << "partial";
                 throw std::runtime_error("disk full");
               }),
               std::runtime_error);
  std::ifstream in(file);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicWrite, MissingDirectoryIsAnError) {
  EXPECT_THROW(write_png(test::temp_dir() / "no" / "such.png", 1, 1, std::vector<float>{0, 0, 0}), IoError);
}

TEST(AtomicWrite, RefusesToOverwriteAnInput) {
  const fs::path file = test::temp_dir() / "in.json";
  std::ofstream(file) << "{}";
  EXPECT_THROW(ensure_not_same_file(file, file), IoError);
  EXPECT_NO_THROW(ensure_not_same_file(file.parent_path() / "other.png", file));
}

TEST(Exr, WritesAFileWithTheChannels) {
  const fs::path file = test::temp_dir() / "a.exr";
  write_exr(file, 2, 2, {"s_c", "mask"}, std::vector<float>(8, 0.5f));
  std::ifstream in(file, std::ios::binary);
  char magic[4];
  in.read(magic, 4);
  EXPECT_EQ(static_cast<unsigned char>(magic[0]), 0x76);  // OpenEXR magic 20000630
  EXPECT_EQ(static_cast<unsigned char>(magic[1]), 0x2f);
  std::string all((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(all.find("s_c"), std::string::npos);
  EXPECT_NE(all.find("mask"), std::string::npos);
}

}  // namespace
}  // namespace cs::io
