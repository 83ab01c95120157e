#include "vtk_xml_counts.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include <cs/io/io_error.h>

namespace cs::ugrid {

namespace {

struct Count {
  const char* attribute;  // as the file writes it, with its opening quote
  double bytes;           // the least one element takes: 3 4-byte coordinates; a type and a connectivity byte
  const char* what;
  double total = 0;
};

std::string size_text(double bytes) {
  return bytes >= 0 ? io::memory_size_text(static_cast<std::size_t>(std::min(bytes, 1.8e19))) : "a size that is not a number";
}

}  // namespace

void check_vtk_xml_counts(const std::filesystem::path& file, const io::ReadPolicy& policy) {
  std::error_code ec;
  const double size = static_cast<double>(std::filesystem::file_size(file, ec));
  std::ifstream in(file, std::ios::binary);
  Count counts[] = {{"NumberOfPoints=\"", 12.0, "points"}, {"NumberOfCells=\"", 2.0, "cells"}};
  // A value is read from where its attribute starts; an attribute that starts within this many
  // bytes of a chunk's end is left to the next chunk, which starts there.
  constexpr std::size_t kTail = 64;
  double room = size;
  bool first = true;
  std::string window, chunk(std::size_t{1} << 20, '\0');
  for (bool last = false; !last;) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    window.append(chunk, 0, static_cast<std::size_t>(in.gcount()));
    if (first) {  // compressed arrays (zlib) inflate at most about 1032 times
      if (window.find("compressor=") != std::string::npos) room = size * 1032.0;
      first = false;
    }
    // The raw appended data that follows the XML may hold anything.
    const std::size_t appended = window.find("<AppendedData");
    last = appended != std::string::npos || !in;
    const std::size_t end = appended != std::string::npos ? appended : window.size();
    const std::size_t scanned = last ? end : (end > kTail ? end - kTail : 0);
    for (Count& c : counts) {
      const std::size_t length = std::strlen(c.attribute);
      for (std::size_t at = window.find(c.attribute); at < scanned; at = window.find(c.attribute, at + 1)) {
        const double count = std::strtod(window.c_str() + at + length, nullptr);
        if (!(count >= 0) || count * c.bytes > room) {
          const std::size_t quote = std::min(window.find('"', at + length), at + length + 24);
          throw io::IoError(file, "header claims " + window.substr(at + length, quote - at - length) + " " + c.what + " (" +
                                      size_text(count * c.bytes) + "); the file has room for " + size_text(room));
        }
        c.total += count;
      }
    }
    window.erase(0, scanned);
  }
  const double need = counts[0].total * counts[0].bytes + counts[1].total * counts[1].bytes;
  const std::string claim = "its pieces' " + std::to_string(static_cast<long long>(std::min(counts[0].total, 9e18))) +
                            " points and " + std::to_string(static_cast<long long>(std::min(counts[1].total, 9e18))) +
                            " cells";
  if (need > room) throw io::IoError(file, "header claims " + claim + " (" + size_text(need) + "); the file has room for " + size_text(room));
  io::check_budget(file, claim, need, policy);
}

}  // namespace cs::ugrid
