#include "cs/io/mesh_header_check.h"

#include <boost/algorithm/string/predicate.hpp>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "cs/io/file_extension.h"
#include "cs/io/io_error.h"
#include "cs/io/text_file.h"

namespace cs::io {
namespace fs = std::filesystem;
namespace {

// OFF: "OFF" (or COFF, NOFF, ...), then "vertices faces edges", then a vertex a line and a
// face a line ("n i1 ... in"), '#' starting comments. Walked line by line, nothing kept.
class OffWalk {
 public:
  explicit OffWalk(const fs::path& file) : file_(file), in_(file, std::ios::binary) {}

  void run(const ReadPolicy& policy) {
    std::string magic = next_tokens_line();
    std::istringstream first(magic);
    std::string word;
    first >> word;
    // The keyword ([ST][C][N][4][n]OFF: "4OFF" begins with a digit) first; assimp also reads
    // an OFF without it, the counts first: walked the same way.
    bool keyword = word.size() >= 3 && word.substr(word.size() - 3) == "OFF";
    const bool headerless = !keyword && !word.empty() && (std::isdigit(static_cast<unsigned char>(word[0])) || word[0] == '-');
    // The keyword with its first count glued on ("OFF1000000000 1 0"): assimp reads the
    // count straight after the keyword, so it is walked so too.
    if (const std::size_t at = word.find("OFF");
        !keyword && !headerless && at != std::string::npos && at <= 5 &&
        word.find_first_not_of("STCN4n") >= at && at + 3 < word.size()) {
      keyword = true;
      first = std::istringstream(magic.substr(magic.find("OFF") + 3));
    }
    if (headerless) first = std::istringstream(magic);
    else if (!keyword) return;  // assimp names what it is
    long long counts[3] = {-1, -1, 0};
    int have = 0;
    for (long long v = 0; have < 3 && first >> v;) counts[have++] = v;  // the counts may follow on the same line
    while (have < 2) {
      const std::string line = next_tokens_line();
      if (line.empty() && in_.eof()) fail("OFF ends before its counts");
      std::istringstream l(line);
      for (long long v = 0; have < 3 && l >> v;) counts[have++] = v;
      if (have < 2 && !l.eof()) fail("OFF header: the counts line '" + line.substr(0, 80) + "' is not 'vertices faces edges'");
    }
    const long long vertices = counts[0], faces = counts[1];
    if (vertices < 0 || faces < 0)
      fail("OFF header: a count of " + std::to_string(std::min(vertices, faces)) + "; counts are 0 or more");
    // The walk allocates nothing and ends with the file: a count that lies is found there
    // ("OFF ends after 1 of its 1000000000 vertices"); the budget comes after it.
    for (long long v = 0; v < vertices; ++v) {
      const std::string line = next_tokens_line();
      if (line.empty()) fail("OFF ends after " + std::to_string(v) + " of its " + std::to_string(vertices) + " vertices");
      std::istringstream l(line);
      for (int c = 0; c < 3; ++c) {
        std::string token;
        if (!(l >> token)) fail("OFF vertex " + std::to_string(v) + " has fewer than 3 coordinates");
        char* end = nullptr;
        const double x = std::strtod(token.c_str(), &end);
        if (end != token.c_str() + token.size())
          fail("OFF vertex " + std::to_string(v) + ": '" + line.substr(0, 80) + "' is not three numbers");
        if (!std::isfinite(x)) fail("OFF vertex " + std::to_string(v) + " has a non-finite coordinate (" + token + ")");
      }
    }
    for (long long f = 0; f < faces; ++f) {
      const std::string line = next_tokens_line();
      if (line.empty()) fail("OFF ends after " + std::to_string(f) + " of its " + std::to_string(faces) + " faces");
      std::istringstream l(line);
      long long n = -1;
      if (!(l >> n) || n < 0 || n > 1000)
        fail("OFF face " + std::to_string(f) + ": '" + line.substr(0, 40) + "' does not begin with its corner count");
      for (long long k = 0; k < n; ++k) {
        long long index = -1;
        std::string token;
        if (!(l >> token)) fail("OFF face " + std::to_string(f) + " has fewer than its " + std::to_string(n) + " corners");
        const auto [end, err] = std::from_chars(token.data(), token.data() + token.size(), index);
        if (err != std::errc() || end != token.data() + token.size() || index < 0 || index >= vertices)
          fail("OFF face " + std::to_string(f) + " names vertex " + token + ", the file has " + std::to_string(vertices));
      }
    }
    check_budget(file_, "OFF header's " + std::to_string(vertices) + " vertices and " + std::to_string(faces) + " faces",
                 static_cast<double>(vertices) * 24 + static_cast<double>(faces) * 12 * 2, policy);
  }

 private:
  // The next line with something on it before any '#', or empty at the end of the file.
  std::string next_tokens_line() {
    for (std::string line; read_line(line);) {
      if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
      if (line.find_first_not_of(" \t\r") != std::string::npos) return line;
    }
    return "";
  }
  // The next line, at most kMaxLine bytes: a file without line breaks must not be read
  // into one string. False at the end of the file.
  bool read_line(std::string& line) {
    in_.getline(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    std::streamsize n = in_.gcount();
    if (in_.fail()) {
      if (!in_.eof()) fail("line " + std::to_string(lines_ + 1) + " is over " + std::to_string(kMaxLine / 1024) +
                           " KiB long (not an OFF file?)");
      if (n == 0) return false;
    }
    if (!in_.eof()) --n;  // the line break, counted but not stored
    line.assign(buffer_.data(), static_cast<std::size_t>(n));
    ++lines_;
    return true;
  }
  [[noreturn]] void fail(const std::string& problem) const { throw IoError(file_, problem); }
  static constexpr std::size_t kMaxLine = 64 * 1024;
  const fs::path& file_;
  std::ifstream in_;
  std::string buffer_ = std::string(kMaxLine, '\0');
  long long lines_ = 0;
};

std::uint32_t le32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 | static_cast<std::uint32_t>(p[2]) << 16 |
         static_cast<std::uint32_t>(p[3]) << 24;
}

// Binary glTF: "glTF", version, total length; then chunks of length, type, data (JSON first).
void check_glb(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  unsigned char head[12] = {};
  in.read(reinterpret_cast<char*>(head), 12);
  if (in.gcount() < 12) throw IoError(file, "binary glTF ends inside its 12-byte header (truncated?)");
  if (std::memcmp(head, "glTF", 4) != 0) return;  // the registry has said what it is
  const std::uint32_t version = le32(head + 4), length = le32(head + 8);
  if (version != 2 && version != 1) throw IoError(file, "binary glTF version " + std::to_string(version) + " (1 and 2 are read)");
  if (length != size)
    throw IoError(file, "binary glTF header says " + std::to_string(length) + " bytes; the file has " + std::to_string(size) +
                            (length > size ? " (truncated?)" : ""));
  if (version == 1) return;
  std::uintmax_t at = 12;
  for (int chunk = 0; at < size; ++chunk) {
    unsigned char c[8] = {};
    in.seekg(static_cast<std::streamoff>(at));
    in.read(reinterpret_cast<char*>(c), 8);
    if (in.gcount() < 8) throw IoError(file, "binary glTF ends inside a chunk header (truncated?)");
    const std::uint32_t chunk_length = le32(c), type = le32(c + 4);
    const char* name = type == 0x4E4F534A ? "JSON" : type == 0x004E4942 ? "BIN" : "a";
    if (chunk == 0 && type != 0x4E4F534A) throw IoError(file, "binary glTF's first chunk is not its JSON");
    if (at + 8 + chunk_length > size)
      throw IoError(file, std::string("binary glTF ends inside its ") + name + " chunk (it claims " +
                              std::to_string(chunk_length) + " bytes, " + std::to_string(size - at - 8) + " are there)");
    at += 8 + chunk_length;
  }
}

// An ASCII STL (not binary: that has its own reader) ends with "endsolid".
void check_ascii_stl(const fs::path& file) {
  if (!boost::algorithm::icontains(last_line(file), "endsolid"))
    throw IoError(file, "truncated ASCII STL (it does not end with 'endsolid')");
}

}  // namespace

void check_mesh_header(const fs::path& file, const ReadPolicy& policy) {
  const std::string ext = lower_extension(file);
  if (ext == ".off") OffWalk(file).run(policy);
  else if (ext == ".glb") check_glb(file);
  else if (ext == ".stl") check_ascii_stl(file);  // called for the files that are not binary STL
}

}  // namespace cs::io
