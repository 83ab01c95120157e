#include <png.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

RgbImage read_png(const std::filesystem::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, file.c_str()))
    throw IoError(file, std::string("cannot read PNG: ") + image.message);
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> bytes(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, bytes.data(), 0, nullptr)) {
    png_image_free(&image);
    throw IoError(file, std::string("cannot read PNG: ") + image.message);
  }
  RgbImage out{static_cast<int>(image.width), static_cast<int>(image.height), {}};
  out.rgb.reserve(bytes.size());
  for (png_byte b : bytes) out.rgb.push_back(b / 255.0f);
  return out;
}

}  // namespace cs::io
