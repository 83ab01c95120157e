#include "cs/io/grid_data.h"

#include <bit>
#include <boost/algorithm/string/case_conv.hpp>
#include <boost/algorithm/string/predicate.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cs/io/io_error.h"
#include "grid_limits.h"

namespace cs::io {
namespace {

// Reads the file's tokens and binary blocks in the order the legacy format puts them.
class Reader {
 public:
  Reader(const std::filesystem::path& file, std::string bytes) : file_(file), bytes_(std::move(bytes)) {}

  std::string line() {
    if (at_ >= bytes_.size()) fail("ends early");
    const auto end = bytes_.find('\n', at_);
    std::string l = bytes_.substr(at_, end == std::string::npos ? std::string::npos : end - at_);
    at_ = end == std::string::npos ? bytes_.size() : end + 1;
    if (!l.empty() && l.back() == '\r') l.pop_back();
    return l;
  }
  std::string word() {
    skip_space();
    if (at_ >= bytes_.size()) fail("ends early");
    const std::size_t start = at_;
    while (at_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[at_]))) ++at_;
    return bytes_.substr(start, at_ - start);
  }
  double number() {
    const std::string w = word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0') fail("expected a number, got '" + w.substr(0, 40) + "'");
    return v;
  }
  long long integer(long long lo, long long hi, const std::string& what) {
    const double v = number();
    if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || v != std::floor(v))
      fail(what + " must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<long long>(v);
  }
  // After a keyword line: binary data starts after the line's newline.
  void to_next_line() {
    const auto end = bytes_.find('\n', at_);
    at_ = end == std::string::npos ? bytes_.size() : end + 1;
  }
  const char* take(std::size_t n) {
    if (bytes_.size() - at_ < n) fail("ends before its data does (truncated?)");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  // Consumes one line; true when it was blank (or the file ended).
  bool done_at_blank_line() {
    if (at_ >= bytes_.size()) return true;
    std::string l = line();
    return l.find_first_not_of(" \t") == std::string::npos;
  }
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - at_; }
  bool done() {
    skip_space();
    return at_ >= bytes_.size();
  }
  [[noreturn]] void fail(const std::string& what) const { throw IoError(file_, what); }
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

 private:
  void skip_space() {
    while (at_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[at_]))) ++at_;
  }
  std::filesystem::path file_;
  std::string bytes_;
  std::size_t at_ = 0;
};

template <class T>
T big_endian(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if constexpr (std::endian::native == std::endian::little) {
    auto* b = reinterpret_cast<unsigned char*>(&v);
    for (std::size_t i = 0; i < sizeof v / 2; ++i) std::swap(b[i], b[sizeof v - 1 - i]);
  }
  return v;
}

// What an array is, for the messages: `what` "VECTORS U", `shape` "100x100x10 points of 3".
struct Claim {
  std::string what, shape;
};

// `count` values of `type` (float, double, unsigned_char, ...), ASCII or big-endian binary.
// A promise the file cannot keep (binary: count x the type's size; ASCII: 2 characters a
// value at least), or one over the budget, fails before anything is allocated. The doubles
// returned are taken from `budget` as passing (`kept`: as held), with `also_kept` bytes more
// that the caller holds from them (the floats of a point array).
std::vector<double> values(Reader& r, limits::Budget& budget, bool binary, const std::string& type, std::size_t count,
                           const Claim& claim, bool kept = false, double also_kept = 0) {
  const std::string t = type;
  std::size_t size = 1;
  if (binary) {
    r.to_next_line();
    size = t == "double" ? 8 : t == "float" ? 4 : (t == "unsigned_char" || t == "char") ? 1 : (t == "int" || t == "unsigned_int") ? 4 : 0;
    if (size == 0) r.fail("unsupported data type '" + type + "'");
  }
  const double need = static_cast<double>(count) * static_cast<double>(binary ? size : 2);
  limits::check_room(r.file(), claim.shape + " " + type + (binary ? "" : " in ASCII, 2 characters a value") + " for " + claim.what,
                     need, static_cast<double>(r.remaining()) + (binary ? 0 : 1),
                     "data shorter than its dimensions promise (truncated?): ");
  const double doubles = static_cast<double>(count) * sizeof(double);
  budget.take(claim.what + " (" + claim.shape + " " + type + ")", also_kept + (kept ? doubles : 0.0), kept ? 0.0 : doubles);
  std::vector<double> out(count);
  if (!binary) {
    for (double& v : out) v = r.number();
    return out;
  }
  const char* p = r.take(count * size);
  for (std::size_t i = 0; i < count; ++i, p += size) {
    if (t == "double") out[i] = big_endian<double>(p);
    else if (t == "float") out[i] = big_endian<float>(p);
    else if (t == "unsigned_char") out[i] = static_cast<unsigned char>(*p);
    else if (t == "char") out[i] = static_cast<signed char>(*p);
    else if (t == "int") out[i] = big_endian<std::int32_t>(p);
    else out[i] = big_endian<std::uint32_t>(p);
  }
  return out;
}

}  // namespace

namespace {

// A point array: its floats are held, the doubles read pass.
GridArray read_array(Reader& r, limits::Budget& budget, bool binary, std::string name, const std::string& type,
                     int components, const glm::ivec3& dims, const std::string& keyword) {
  const std::size_t count = static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) *
                            static_cast<std::size_t>(dims.z) * static_cast<std::size_t>(components);
  const Claim claim{keyword + " " + name,
                    limits::dims_text({dims.x, dims.y, dims.z}) + " points of " + std::to_string(components)};
  const std::vector<double> v = values(r, budget, binary, type, count, claim, false, static_cast<double>(count) * sizeof(float));
  GridArray a{std::move(name), components, {}};
  a.values.assign(v.begin(), v.end());
  return a;
}

std::vector<double> coordinates(Reader& r, limits::Budget& budget, bool binary, int expected, const std::string& axis) {
  const long long n = r.integer(1, limits::kMaxAxisSamples, axis + "_COORDINATES");
  if (n != expected) r.fail(axis + "_COORDINATES has " + std::to_string(n) + " values for DIMENSIONS " + std::to_string(expected));
  const std::string type = r.word();
  return values(r, budget, binary, type, static_cast<std::size_t>(n),
                {axis + "_COORDINATES", std::to_string(n) + " coordinates of"}, true);
}

}  // namespace

std::string legacy_vtk_dataset(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("# vtk DataFile", 0) != 0) return "";
  const auto at = boost::algorithm::to_upper_copy(head).find("DATASET");
  if (at == std::string::npos) return "";
  std::istringstream words(head.substr(at + 7));
  std::string dataset;
  words >> dataset;
  return boost::algorithm::to_upper_copy(dataset);
}

GridData read_vtk_legacy_grid(const std::filesystem::path& file, const ReadPolicy& policy) {
  Reader r(file, read_file_bytes(file, policy));
  limits::Budget budget(file, policy);
  budget.take("the whole file", static_cast<double>(r.remaining()));
  if (r.line().rfind("# vtk DataFile", 0) != 0) r.fail("not a VTK legacy file (no '# vtk DataFile' line)");
  (void)r.line();  // title
  const std::string format = boost::algorithm::to_upper_copy(r.word());
  if (format != "ASCII" && format != "BINARY") r.fail("expected ASCII or BINARY, got '" + format.substr(0, 40) + "'");
  const bool binary = format == "BINARY";
  if (!boost::algorithm::iequals(r.word(), "DATASET")) r.fail("expected DATASET");
  const std::string dataset = boost::algorithm::to_upper_copy(r.word());
  const bool rectilinear = dataset == "RECTILINEAR_GRID";
  if (dataset != "STRUCTURED_POINTS" && !rectilinear)
    r.fail("dataset " + dataset.substr(0, 40) + " is not a grid this reader knows (STRUCTURED_POINTS, RECTILINEAR_GRID)");
  GridData g;
  bool have_dims = false;
  std::size_t points = 0;
  while (!r.done()) {
    const std::string key = boost::algorithm::to_upper_copy(r.word());
    if (key == "DIMENSIONS") {
      for (int a = 0; a < 3; ++a) g.dims[a] = static_cast<int>(r.integer(1, limits::kMaxAxisSamples, "DIMENSIONS"));
      have_dims = true;
    } else if (key == "ORIGIN" && !rectilinear) {
      g.origin = {r.number(), r.number(), r.number()};
    } else if ((key == "SPACING" || key == "ASPECT_RATIO") && !rectilinear) {
      g.spacing = {r.number(), r.number(), r.number()};
    } else if (rectilinear && (key == "X_COORDINATES" || key == "Y_COORDINATES" || key == "Z_COORDINATES")) {
      if (!have_dims) r.fail(key + " before DIMENSIONS");
      const int a = key[0] - 'X';
      g.axes[static_cast<std::size_t>(a)] = coordinates(r, budget, binary, g.dims[a], key.substr(0, 1));
    } else if (key == "POINT_DATA") {
      points = static_cast<std::size_t>(r.integer(1, 1LL << 34, "POINT_DATA"));
      if (!have_dims) r.fail("POINT_DATA before DIMENSIONS");
      if (points != g.points()) r.fail("POINT_DATA " + std::to_string(points) + " does not match DIMENSIONS");
    } else if (key == "METADATA") {
      // VTK 9 writes array information (component names, ranges) here: skipped up to the
      // blank line that ends it.
      r.to_next_line();
      while (!r.done_at_blank_line()) {
      }
    } else if (key == "FIELD") {
      if (points == 0) r.fail("FIELD before POINT_DATA (cell or dataset fields are not read)");
      (void)r.word();  // the field's name
      const long long arrays = r.integer(0, 1000, "FIELD array count");
      for (long long i = 0; i < arrays; ++i) {
        std::string name = r.word();
        const int components = static_cast<int>(r.integer(1, 16, "FIELD components"));
        const long long tuples = r.integer(0, 1LL << 34, "FIELD tuples");
        const std::string type = r.word();
        if (static_cast<std::size_t>(tuples) != points) {  // not point data: read and dropped
          (void)values(r, budget, binary, type, static_cast<std::size_t>(tuples) * static_cast<std::size_t>(components),
                       {"FIELD " + name, std::to_string(tuples) + " tuples of " + std::to_string(components)});
          continue;
        }
        g.arrays.push_back(read_array(r, budget, binary, std::move(name), type, components, g.dims, "FIELD"));
      }
    } else if (key == "CELL_DATA") {
      r.fail("CELL_DATA is not read (give the field as POINT_DATA)");
    } else if (key == "VECTORS") {
      if (points == 0) r.fail("VECTORS before POINT_DATA");
      std::string name = r.word();
      const std::string type = r.word();
      if (g.active_vectors.empty()) g.active_vectors = name;
      g.arrays.push_back(read_array(r, budget, binary, std::move(name), type, 3, g.dims, "VECTORS"));
    } else if (key == "SCALARS") {
      if (points == 0) r.fail("SCALARS before POINT_DATA");
      std::string name = r.word();
      const std::string type = r.word();
      // An optional component count, then LOOKUP_TABLE on its own line.
      std::string next = r.word();
      int components = 1;
      if (!boost::algorithm::iequals(next, "LOOKUP_TABLE")) {
        components = std::atoi(next.c_str());
        if (components < 1 || components > 4) r.fail("SCALARS " + name + ": bad component count");
        next = r.word();
      }
      if (!boost::algorithm::iequals(next, "LOOKUP_TABLE")) r.fail("SCALARS " + name + ": expected LOOKUP_TABLE");
      (void)r.word();  // table name
      if (g.active_scalars.empty()) g.active_scalars = name;
      g.arrays.push_back(read_array(r, budget, binary, std::move(name), type, components, g.dims, "SCALARS"));
    } else {
      r.fail("unexpected '" + key.substr(0, 40) + "' (this reader knows DIMENSIONS, ORIGIN, SPACING, " +
             "X/Y/Z_COORDINATES, POINT_DATA, VECTORS, SCALARS)");
    }
  }
  if (!have_dims) r.fail("no DIMENSIONS");
  if (rectilinear)
    for (int a = 0; a < 3; ++a)
      if (g.axes[static_cast<std::size_t>(a)].empty()) r.fail(std::string(1, static_cast<char>('X' + a)) + "_COORDINATES missing");
  check_grid(g, file);
  return g;
}

}  // namespace cs::io
