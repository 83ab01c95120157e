#pragma once
// Image files out. All writers go through write_atomically and throw IoError.
#include <filesystem>
#include <string>
#include <vector>

namespace cs::io {

// 8-bit RGB PNG from float RGB (row 0 at the top), values clamped to [0, 1] and rounded;
// no transfer function is applied (the values are display values).
void write_png(const std::filesystem::path& file, int width, int height, const std::vector<float>& rgb);
// The 8-bit values write_png stores (clamped, rounded; NaN as 0), and the PNG file's bytes
// in memory (for a notebook's inline image).
[[nodiscard]] std::vector<unsigned char> to_rgb8(const std::vector<float>& rgb);
[[nodiscard]] std::vector<unsigned char> encode_png(int width, int height, const std::vector<float>& rgb);

// NumPy .npy, float32 little-endian, shape (height, width, channels), row 0 at the top.
void write_npy(const std::filesystem::path& file, int width, int height, int channels,
               const std::vector<float>& data);

// OpenEXR with one float32 channel per name, `data` interleaved as for write_npy.
void write_exr(const std::filesystem::path& file, int width, int height,
               const std::vector<std::string>& channel_names, const std::vector<float>& data);

// Reading back, for tests and tools: shape and data of a float32 .npy written as above.
struct NpyArray {
  std::vector<std::size_t> shape;
  std::vector<float> data;
};
[[nodiscard]] NpyArray read_npy(const std::filesystem::path& file);

// 8-bit RGB PNG in, as floats in [0, 1].
struct RgbImage {
  int width = 0, height = 0;
  std::vector<float> rgb;
};
[[nodiscard]] RgbImage read_png(const std::filesystem::path& file);

// A PNG with an alpha channel: `rgb` as write_png stores it, `alpha` (width * height, 0..1)
// the coverage; the colour is not multiplied by it (PNG's alpha is straight).
void write_png_rgba(const std::filesystem::path& file, int width, int height, const std::vector<float>& rgb,
                    const std::vector<float>& alpha);
struct RgbaImage {
  int width = 0, height = 0;
  std::vector<float> rgb, alpha;
};
[[nodiscard]] RgbaImage read_png_rgba(const std::filesystem::path& file);

}  // namespace cs::io
