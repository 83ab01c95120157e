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
  // An attribute's name cut by a chunk's end is found whole in the next chunk, which keeps
  // this many bytes of the last; a value is read once its closing quote is in the window.
  constexpr std::size_t kTail = 64, kMaxValue = 4096;
  double room = size;
  bool first = true;
  std::string window, chunk(std::size_t{1} << 20, '\0');
  for (bool last = false; !last;) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    window.append(chunk, 0, static_cast<std::size_t>(in.gcount()));
    if (first) {  // compressed arrays (zlib) inflate at most about 1032 times: the VTKFile tag says so
      const std::size_t tag = window.find("<VTKFile");
      const std::size_t tag_end = tag == std::string::npos ? tag : window.find('>', tag);
      if (tag != std::string::npos && window.substr(tag, tag_end - tag).find("compressor=") != std::string::npos)
        room = size * 1032.0;
      first = false;
    }
    // The raw appended data that follows the XML may hold anything (not in a comment).
    std::size_t appended = window.find("<AppendedData");
    while (appended != std::string::npos) {
      const std::size_t open = window.rfind("<!--", appended);
      if (open == std::string::npos || window.find("-->", open) < appended) break;
      appended = window.find("<AppendedData", appended + 1);
    }
    last = appended != std::string::npos || !in;
    const std::size_t end = appended != std::string::npos ? appended : window.size();
    std::size_t cut = last ? end : (end > kTail ? end - kTail : 0);
    // A value whose closing quote is not here yet is read with the next chunk.
    for (const Count& c : counts) {
      const std::size_t length = std::strlen(c.attribute);
      for (std::size_t at = window.find(c.attribute); at < cut; at = window.find(c.attribute, at + 1)) {
        const std::size_t quote = window.find('"', at + length);
        if (quote == std::string::npos && !last && window.size() - at - length <= kMaxValue) {
          cut = at;
          break;
        }
        if (quote == std::string::npos ? window.size() - at - length > kMaxValue : quote - at - length > kMaxValue)
          throw io::IoError(file, std::string("a ") + c.what + " count (" + c.attribute + "...) over " +
                                      std::to_string(kMaxValue) + " characters long");
      }
    }
    for (Count& c : counts) {
      const std::size_t length = std::strlen(c.attribute);
      for (std::size_t at = window.find(c.attribute); at < cut; at = window.find(c.attribute, at + 1)) {
        const double count = std::strtod(window.c_str() + at + length, nullptr);
        if (!(count >= 0) || count * c.bytes > room) {
          // The value as written, without its padding, 24 characters at most.
          const std::size_t quote = std::min(window.find('"', at + length), at + length + kMaxValue);
          std::string value = window.substr(at + length, quote - at - length);
          value.erase(0, value.find_first_not_of(" \t\r\n"));
          value = value.substr(0, std::min(value.find_last_not_of(" \t\r\n") + 1, std::size_t{24}));
          throw io::IoError(file, "header claims " + value + " " + c.what + " (" + size_text(count * c.bytes) +
                                      "); the file has room for " + size_text(room));
        }
        c.total += count;
      }
    }
    window.erase(0, cut);
  }
  const double need = counts[0].total * counts[0].bytes + counts[1].total * counts[1].bytes;
  const std::string claim = "its pieces' " + std::to_string(static_cast<long long>(std::min(counts[0].total, 9e18))) +
                            " points and " + std::to_string(static_cast<long long>(std::min(counts[1].total, 9e18))) +
                            " cells";
  if (need > room) throw io::IoError(file, "header claims " + claim + " (" + size_text(need) + "); the file has room for " + size_text(room));
  io::check_budget(file, claim, need, policy);
}

}  // namespace cs::ugrid
