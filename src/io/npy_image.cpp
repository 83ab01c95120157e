#include <bit>
#include <charconv>
#include <limits>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cs/io/atomic_write.h"
#include "cs/io/image_writers.h"
#include "cs/io/io_error.h"

namespace cs::io {

static_assert(std::endian::native == std::endian::little, "NPY writer assumes little-endian");

namespace {
constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicLength = 6;
constexpr std::size_t kMaxHeader = 65535;
}  // namespace

void write_npy(const std::filesystem::path& file, int width, int height, int channels,
               const std::vector<float>& data) {
  std::ostringstream dict;
  dict << "{'descr': '<f4', 'fortran_order': False, 'shape': (" << height << ", " << width << ", "
       << channels << "), }";
  std::string header = dict.str();
  // Version 1.0: magic, 2 version bytes, 2 length bytes, then the header padded with spaces
  // and ended by a newline so that the data starts on a 64-byte boundary.
  const std::size_t prefix = kMagicLength + 4;
  const std::size_t total = (prefix + header.size() + 1 + 63) / 64 * 64;
  header.append(total - prefix - header.size() - 1, ' ');
  header.push_back('\n');
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    const auto len = static_cast<std::uint16_t>(header.size());
    out.write(kMagic, kMagicLength);
    out.put(1).put(0);
    out.put(static_cast<char>(len & 0xff)).put(static_cast<char>(len >> 8));
    out << header;
    out.write(reinterpret_cast<const char*>(data.data()),
              static_cast<std::streamsize>(data.size() * sizeof(float)));
    if (!out.flush()) throw IoError(file, "cannot write NPY data");
  });
}

NpyArray read_npy(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file, "cannot open");
  char magic[kMagicLength + 4];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, kMagicLength) != 0)
    throw IoError(file, "not an NPY file");
  if (magic[6] != 1) throw IoError(file, "unsupported NPY version");
  const std::size_t len = static_cast<unsigned char>(magic[8]) | (static_cast<unsigned char>(magic[9]) << 8);
  std::string header(len, '\0');
  if (len > kMaxHeader || !in.read(header.data(), static_cast<std::streamsize>(len)))
    throw IoError(file, "truncated NPY header");
  if (header.find("'descr': '<f4'") == std::string::npos || header.find("'fortran_order': False") == std::string::npos)
    throw IoError(file, "NPY data is not C-ordered little-endian float32");
  const std::size_t open = header.find("'shape': (");
  const std::size_t close = open == std::string::npos ? open : header.find(')', open);
  if (close == std::string::npos) throw IoError(file, "NPY header has no shape");
  const std::size_t first = open + 10;
  const std::string shape = header.substr(first, close - first);
  if (shape.find_first_not_of("0123456789, ") != std::string::npos) throw IoError(file, "NPY shape is malformed");
  NpyArray a;
  std::size_t count = 1;
  std::istringstream dims(shape);
  for (std::string d; std::getline(dims, d, ',');) {
    const std::size_t b = d.find_first_not_of(' '), e = d.find_last_not_of(' ');
    if (b == std::string::npos) continue;
    std::size_t n = 0;
    const auto [ptr, ec] = std::from_chars(d.data() + b, d.data() + e + 1, n);
    if (ec != std::errc() || ptr != d.data() + e + 1) throw IoError(file, "NPY shape is malformed");
    if (n != 0 && count > std::numeric_limits<std::size_t>::max() / sizeof(float) / n)
      throw IoError(file, "NPY shape is too large");
    a.shape.push_back(n);
    count *= n;
  }
  // The data must be there before anything is allocated for it.
  const std::streamoff data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const auto available = static_cast<std::size_t>(in.tellg() - data_start);
  if (available < count * sizeof(float)) throw IoError(file, "truncated NPY data");
  in.seekg(data_start);
  a.data.resize(count);
  if (!in.read(reinterpret_cast<char*>(a.data.data()), static_cast<std::streamsize>(count * sizeof(float))))
    throw IoError(file, "truncated NPY data");
  return a;
}

}  // namespace cs::io
