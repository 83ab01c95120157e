#include <png.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cs/io/atomic_write.h"
#include "cs/io/image_writers.h"
#include "cs/io/io_error.h"

namespace cs::io {

std::vector<unsigned char> to_rgb8(const std::vector<float>& rgb) {
  std::vector<unsigned char> bytes(rgb.size());
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    const float v = std::isfinite(rgb[i]) ? std::clamp(rgb[i], 0.0f, 1.0f) : 0.0f;
    bytes[i] = static_cast<unsigned char>(std::lround(v * 255.0f));
  }
  return bytes;
}

namespace {
png_image rgb_image(int width, int height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  return image;
}
}  // namespace

std::vector<unsigned char> encode_png(int width, int height, const std::vector<float>& rgb) {
  const std::vector<unsigned char> bytes = to_rgb8(rgb);
  png_image image = rgb_image(width, height);
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, bytes.data(), 0, nullptr))
    throw std::runtime_error(std::string("cannot encode PNG: ") + image.message);
  std::vector<unsigned char> out(size);
  image = rgb_image(width, height);
  if (!png_image_write_to_memory(&image, out.data(), &size, 0, bytes.data(), 0, nullptr))
    throw std::runtime_error(std::string("cannot encode PNG: ") + image.message);
  out.resize(size);
  return out;
}

void write_png(const std::filesystem::path& file, int width, int height, const std::vector<float>& rgb) {
  const std::vector<unsigned char> bytes = to_rgb8(rgb);
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    png_image image = rgb_image(width, height);
    if (!png_image_write_to_file(&image, tmp.c_str(), 0, bytes.data(), 0, nullptr))
      throw IoError(file, std::string("cannot write PNG: ") + image.message);
  });
}

void write_png_rgba(const std::filesystem::path& file, int width, int height, const std::vector<float>& rgb,
                    const std::vector<float>& alpha) {
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  if (rgb.size() != 3 * pixels || alpha.size() != pixels)
    throw std::invalid_argument("write_png_rgba: " + std::to_string(rgb.size()) + " colour values and " +
                                std::to_string(alpha.size()) + " alpha values for " + std::to_string(pixels) +
                                " pixels");
  const std::vector<unsigned char> colour = to_rgb8(rgb), coverage = to_rgb8(alpha);
  std::vector<unsigned char> bytes(4 * pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    for (int c = 0; c < 3; ++c) bytes[4 * i + c] = colour[3 * i + c];
    bytes[4 * i + 3] = coverage[i];
  }
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    png_image image = rgb_image(width, height);
    image.format = PNG_FORMAT_RGBA;
    if (!png_image_write_to_file(&image, tmp.c_str(), 0, bytes.data(), 0, nullptr))
      throw IoError(file, std::string("cannot write PNG: ") + image.message);
  });
}

namespace {
// The file's pixels as 8-bit `format` (PNG_FORMAT_RGB, PNG_FORMAT_RGBA), converted by libpng.
std::vector<png_byte> read_png_pixels(const std::filesystem::path& file, png_uint_32 format, int& width, int& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, file.c_str()))
    throw IoError(file, std::string("cannot read PNG: ") + image.message);
  image.format = format;
  std::vector<png_byte> bytes(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, bytes.data(), 0, nullptr)) {
    png_image_free(&image);
    throw IoError(file, std::string("cannot read PNG: ") + image.message);
  }
  width = static_cast<int>(image.width), height = static_cast<int>(image.height);
  return bytes;
}
}  // namespace

RgbaImage read_png_rgba(const std::filesystem::path& file) {
  RgbaImage out;
  const std::vector<png_byte> bytes = read_png_pixels(file, PNG_FORMAT_RGBA, out.width, out.height);
  for (std::size_t i = 0; i + 3 < bytes.size(); i += 4) {
    for (int c = 0; c < 3; ++c) out.rgb.push_back(bytes[i + c] / 255.0f);
    out.alpha.push_back(bytes[i + 3] / 255.0f);
  }
  return out;
}

RgbImage read_png(const std::filesystem::path& file) {
  RgbImage out;
  const std::vector<png_byte> bytes = read_png_pixels(file, PNG_FORMAT_RGB, out.width, out.height);
  out.rgb.reserve(bytes.size());
  for (png_byte b : bytes) out.rgb.push_back(b / 255.0f);
  return out;
}

}  // namespace cs::io
