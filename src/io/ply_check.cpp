#include "cs/io/ply_check.h"

#include <boost/algorithm/string/predicate.hpp>
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <numeric>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cs/io/io_error.h"

namespace cs::io {

namespace {
namespace fs = std::filesystem;

constexpr std::size_t kHeaderLimit = 64 * 1024;       // assimp's header reader has no end of its own
constexpr std::size_t kChunk = std::size_t{1} << 20;  // bytes read at a time
constexpr double kMaxCorners = 1000;                  // a face's vertex_indices; more is no polygon
constexpr std::size_t kMaxNumberChars = 1024;         // an ASCII value longer is not a number
constexpr double kValueBytes = 4;                     // memory estimate: a scalar (float or int)
constexpr double kListBytes = 12;                     // memory estimate: a list (a triangle's 3 ints)

// ---- Types and the header's model ----

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Type> parse_type(std::string_view name) {
  struct Named {
    std::string_view name;
    Type type;
  };
  // Both spellings the PLY documents give (and assimp reads).
  static constexpr Named kTypes[] = {
      {"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::UInt8},    {"uint8", Type::UInt8},
      {"short", Type::Int16},   {"int16", Type::Int16},     {"ushort", Type::UInt16},  {"uint16", Type::UInt16},
      {"int", Type::Int32},     {"int32", Type::Int32},     {"uint", Type::UInt32},    {"uint32", Type::UInt32},
      {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64}};
  for (const Named& n : kTypes)
    if (n.name == name) return n.type;
  return std::nullopt;
}

std::size_t size_of(Type t) {
  switch (t) {
    case Type::Int8:
    case Type::UInt8: return 1;
    case Type::Int16:
    case Type::UInt16: return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32: return 4;
    case Type::Float64: return 8;
  }
  return 0;
}

bool is_integer(Type t) { return t != Type::Float32 && t != Type::Float64; }

// What the checker looks at in a property besides its size.
enum class Role {
  Plain,       // read past
  Coordinate,  // a vertex's x, y or z: must be finite
  Corners,     // a face's vertex_indices: 0..kMaxCorners entries, each a vertex of the file
};

struct Property {
  std::string name;
  bool is_list = false;
  Type count_type = Type::UInt8;  // lists only
  Type type = Type::Float32;      // the value's, or each list item's
  Role role = Role::Plain;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Format { Ascii, LittleEndian, BigEndian };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::uint64_t data_offset = 0;  // where the records begin: after the end_header line
  std::uint64_t vertices = 0;     // the "vertex" element's count: what faces may name
};

// ---- Words for messages ----

// `text` as a message quotes it: at most 40 characters, the unprintable as '?'.
std::string in_quotes(std::string_view text) {
  constexpr std::size_t kShown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
  }
  if (text.size() > kShown) out += "...";
  return out + "'";
}

// One record of `e`: "vertex", "face", "'edge' element".
std::string record_word(const Element& e) {
  if (e.name == "vertex" || e.name == "face") return e.name;
  return in_quotes(e.name) + " element";
}

// "3 vertices", "1 face", "2 'edge' elements".
std::string count_text(const Element& e, std::uint64_t n) {
  std::string word = record_word(e);
  if (n != 1) word = e.name == "vertex" ? "vertices" : word + "s";
  return std::to_string(n) + " " + word;
}

// Record `i` of `e`, numbered from 0 as in the file: "face 2".
std::string record_text(const Element& e, std::uint64_t i) { return record_word(e) + " " + std::to_string(i); }

// A value for a message: whole numbers without a decimal point, others as short as they round-trip.
std::string number_text(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<std::int64_t>(v));
  char s[32];
  const auto r = std::to_chars(s, s + sizeof s, v);
  return std::string(s, r.ptr);
}

// ---- The header ----

// The header, line by line: what each element holds, and where its records begin.
struct HeaderParser {
  const fs::path& file;
  Header header;
  bool have_format = false;

  [[noreturn]] void fail(const std::string& problem) const { throw IoError(file, "PLY header: " + problem); }

  static std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      if (j > i) out.push_back(line.substr(i, j - i));
      i = j;
    }
    return out;
  }

  // `head`: the file's first bytes (up to kHeaderLimit) of its `file_size`.
  Header parse(std::string_view head, std::uint64_t file_size) {
    const bool whole_file = head.size() == file_size;
    std::size_t pos = 0;
    for (bool first = true;; first = false) {
      const std::size_t end = head.find('\n', pos);
      // A line cut off by the 64 KiB is no line; the file's own last line is.
      if (end == std::string_view::npos && !whole_file) fail("no 'end_header' line in its first 64 KiB");
      const std::string_view line = head.substr(pos, end == std::string_view::npos ? head.size() - pos : end - pos);
      const std::vector<std::string_view> w = words(line);
      if (first) {
        if (w.size() != 1 || w[0] != "ply") fail("the first line is " + in_quotes(line) + ", not 'ply'");
      } else if (w.size() == 1 && w[0] == "end_header") {
        header.data_offset = end == std::string_view::npos ? file_size : end + 1;
        break;
      } else {
        parse_line(line, w);
      }
      if (end == std::string_view::npos) fail("no 'end_header' line");
      pos = end + 1;
    }
    if (!have_format) fail("no 'format' line before 'end_header'");
    assign_roles();
    return header;
  }

  void parse_line(std::string_view line, const std::vector<std::string_view>& w) {
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") return;
    if (w[0] == "format") return parse_format(line, w);
    if (w[0] == "element") return parse_element(line, w);
    if (w[0] == "property") return parse_property(line, w);
    // Other lines: assimp skips them too.
  }

  void parse_format(std::string_view line, const std::vector<std::string_view>& w) {
    if (have_format) fail("a second format line, " + in_quotes(line));
    if (w.size() < 2) fail("the format line names no format");
    if (w[1] == "ascii") header.format = Format::Ascii;
    else if (w[1] == "binary_little_endian") header.format = Format::LittleEndian;
    else if (w[1] == "binary_big_endian") header.format = Format::BigEndian;
    else fail("unknown format " + in_quotes(w[1]) + " (expected ascii, binary_little_endian or binary_big_endian)");
    have_format = true;
  }

  void parse_element(std::string_view line, const std::vector<std::string_view>& w) {
    if (w.size() != 3) fail("line " + in_quotes(line) + " is not 'element <name> <count>'");
    Element e;
    e.name = std::string(w[1]);
    // Digits only: from_chars would take a '-' and strtoul would wrap it.
    const std::string_view n = w[2];
    const auto r = std::from_chars(n.data(), n.data() + n.size(), e.count);
    if (n[0] == '-' || n[0] == '+' || r.ec != std::errc{} || r.ptr != n.data() + n.size())
      fail("element " + in_quotes(e.name) + " has count " + in_quotes(n) + "; a count is a whole number, 0 or more");
    header.elements.push_back(std::move(e));
  }

  Type type_of(const Element& e, std::string_view property, std::string_view name) const {
    const auto t = parse_type(name);
    if (!t)
      fail("element " + in_quotes(e.name) + " property " + in_quotes(property) + " has unknown type " + in_quotes(name) +
           " (known: char, uchar, short, ushort, int, uint, float, double, int8 ... uint32, float32, float64)");
    return *t;
  }

  void parse_property(std::string_view line, const std::vector<std::string_view>& w) {
    if (header.elements.empty()) fail("property line " + in_quotes(line) + " comes before any element");
    Element& e = header.elements.back();
    Property p;
    if (w.size() == 5 && w[1] == "list") {
      p.is_list = true;
      p.name = std::string(w[4]);
      p.count_type = type_of(e, p.name, w[2]);
      p.type = type_of(e, p.name, w[3]);
      // A float count is no count: assimp would cast whatever it reads.
      if (!is_integer(p.count_type))
        fail("element " + in_quotes(e.name) + " list " + in_quotes(p.name) + " has count type " + in_quotes(w[2]) +
             "; a list's count must be an integer type");
    } else if (w.size() == 3 && w[1] != "list") {
      p.name = std::string(w[2]);
      p.type = type_of(e, p.name, w[1]);
    } else {
      fail("line " + in_quotes(line) +
           " is not 'property <type> <name>' or 'property list <count type> <item type> <name>'");
    }
    e.properties.push_back(std::move(p));
  }

  void assign_roles() {
    bool have_vertices = false;
    for (Element& e : header.elements) {
      if (e.name == "vertex" && !have_vertices) {
        have_vertices = true;
        header.vertices = e.count;
      }
      for (Property& p : e.properties) {
        if (e.name == "vertex" && !p.is_list && (p.name == "x" || p.name == "y" || p.name == "z"))
          p.role = Role::Coordinate;
        if (e.name == "face" && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index"))
          p.role = Role::Corners;
      }
    }
  }
};

// ---- What the counts need ----

// Whether the counts can be true of the file: a binary record takes at least its scalars'
// bytes and its lists' counts; an ASCII one at least 2 bytes a value ("0 ") and a list's count.
// The walks rely on it: a fixed-size element's bytes then fit in 64 bits.
void check_room(const fs::path& file, const Header& h, std::uint64_t file_size) {
  const bool ascii = h.format == Format::Ascii;
  const std::uint64_t data = file_size - std::min(file_size, h.data_offset);
  // Bytes (binary) or values (ASCII) the elements before have left; the last value needs no space.
  std::uint64_t left = ascii ? (data + 1) / 2 : data;
  for (const Element& e : h.elements) {
    std::uint64_t least = 0;
    for (const Property& p : e.properties) least += ascii ? 1 : size_of(p.is_list ? p.count_type : p.type);
    if (least == 0 || e.count == 0) continue;
    const std::uint64_t room = left / least;
    if (e.count > room)
      throw IoError(file, "PLY header claims " + count_text(e, e.count) + "; the file has room for " + std::to_string(room));
    left -= e.count * least;
  }
}

// The memory the counts imply once read (kValueBytes a scalar, kListBytes a list, at least one
// value a record), against the budget; the message names the elements that take most of it.
void check_memory(const fs::path& file, const Header& h, const ReadPolicy& policy) {
  std::vector<double> bytes;
  for (const Element& e : h.elements) {
    double record = 0;
    for (const Property& p : e.properties) record += p.is_list ? kListBytes : kValueBytes;
    bytes.push_back(static_cast<double>(e.count) * std::max(record, kValueBytes));
  }
  const double total = std::accumulate(bytes.begin(), bytes.end(), 0.0);
  if (total <= static_cast<double>(policy.memory_budget)) return;
  // The biggest, up to three, until they make 90%: "PLY header's 100000000 vertices".
  std::vector<std::size_t> order(bytes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return bytes[a] > bytes[b]; });
  std::vector<std::size_t> named;
  double covered = 0;
  for (std::size_t i : order) {
    if (named.size() == 3 || covered >= 0.9 * total) break;
    named.push_back(i);
    covered += bytes[i];
  }
  std::sort(named.begin(), named.end());  // in the file's order
  std::string what = "PLY header's ";
  for (std::size_t k = 0; k < named.size(); ++k) {
    if (k > 0) what += k + 1 == named.size() ? " and " : ", ";
    what += count_text(h.elements[named[k]], h.elements[named[k]].count);
  }
  check_budget(file, what, total, policy);
}

// ---- Reading ----

// The file from `offset` on, through one buffer of kChunk bytes: nothing grows with the file.
class ChunkReader {
 public:
  ChunkReader(const fs::path& file, std::uint64_t offset) : in_(file, std::ios::binary), buffer_(kChunk) {
    if (!in_) throw IoError(file, "cannot open it");
    in_.seekg(static_cast<std::streamoff>(offset));
  }

  // The next n (<= kChunk) bytes, or nullptr where the file ends first.
  const unsigned char* take(std::size_t n) {
    if (end_ - pos_ < n && !fill(n)) return nullptr;
    const unsigned char* p = buffer_.data() + pos_;
    pos_ += n;
    return p;
  }

  // Reads past n bytes; returns how many there were (n unless the file ends first).
  std::uint64_t skip(std::uint64_t n) {
    std::uint64_t done = 0;
    while (done < n) {
      if (pos_ == end_ && !fill(1)) break;
      const std::uint64_t k = std::min<std::uint64_t>(end_ - pos_, n - done);
      pos_ += static_cast<std::size_t>(k);
      done += k;
    }
    return done;
  }

  // The next whitespace-separated token, empty at the end of the file; valid until the next
  // call. A token longer than the buffer comes back cut at kChunk bytes.
  std::string_view token() {
    for (;;) {
      while (pos_ < end_ && is_space(buffer_[pos_])) ++pos_;
      if (pos_ < end_) break;
      if (!fill(1)) return {};
    }
    std::size_t n = 0;
    for (;;) {
      while (pos_ + n < end_ && !is_space(buffer_[pos_ + n])) ++n;
      if (pos_ + n < end_ || n == buffer_.size()) break;
      if (!fill(n + 1)) break;  // the file ends with this token
    }
    const std::string_view t(reinterpret_cast<const char*>(buffer_.data()) + pos_, n);
    pos_ += n;
    return t;
  }

 private:
  static bool is_space(unsigned char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

  // Moves what is unread to the front and reads until n bytes are there; false at the file's end.
  bool fill(std::size_t n) {
    if (pos_ > 0) {
      std::memmove(buffer_.data(), buffer_.data() + pos_, end_ - pos_);
      end_ -= pos_;
      pos_ = 0;
    }
    while (end_ < n && !at_end_) {
      in_.read(reinterpret_cast<char*>(buffer_.data() + end_), static_cast<std::streamsize>(buffer_.size() - end_));
      const auto got = static_cast<std::size_t>(in_.gcount());
      end_ += got;
      if (got == 0 || !in_) at_end_ = true;  // a read error reads as the end: "ends after"
    }
    return end_ >= n;
  }

  std::ifstream in_;
  std::vector<unsigned char> buffer_;
  std::size_t pos_ = 0, end_ = 0;  // unread bytes: [pos_, end_)
  bool at_end_ = false;
};

// The number an ASCII token spells (as assimp's fast_atof would read it), or nullopt.
std::optional<double> parse_number(std::string_view t) {
  if (t.size() > kMaxNumberChars) return std::nullopt;
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);  // from_chars takes no '+'
  if (t.empty() || t[0] == '+' || (t[0] == '-' && t.size() > 1 && t[1] == '+')) return std::nullopt;
  double v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ptr != t.data() + t.size()) return std::nullopt;
  if (r.ec == std::errc::result_out_of_range) {
    // Past double's range: an overflow (1e999) reads as infinity, an underflow (1e-999) as 0.
    // The decimal exponent of the first significant digit tells which.
    const std::size_t e = t.find_first_of("eE");
    const std::string_view mantissa = t.substr(0, e);
    long long exponent = 0;
    if (e != std::string_view::npos) {
      std::string_view x = t.substr(e + 1);
      if (!x.empty() && x[0] == '+') x.remove_prefix(1);
      if (std::from_chars(x.data(), x.data() + x.size(), exponent).ec != std::errc{})
        exponent = x[0] == '-' ? -1'000'000 : 1'000'000;  // beyond long long: its sign decides
    }
    const std::size_t first = mantissa.find_first_of("123456789");
    const std::size_t point = std::min(mantissa.find('.'), mantissa.size());
    const long long magnitude = first < point ? static_cast<long long>(point - first) - 1
                                              : -static_cast<long long>(first - point);
    const bool negative = t[0] == '-';
    if (magnitude + exponent > 0) return negative ? -HUGE_VAL : HUGE_VAL;
    return negative ? -0.0 : 0.0;
  }
  if (r.ec != std::errc{}) return std::nullopt;
  return v;
}

// ---- The walks ----

// Messages both walks give.
struct Faults {
  const fs::path& file;
  const Header& header;

  [[noreturn]] void ends(const char* format, const Element& e, std::uint64_t complete) const {
    throw IoError(file, std::string(format) + " PLY ends after " + std::to_string(complete) + " of its " +
                            count_text(e, e.count));
  }
  void coordinate(const Element& e, std::uint64_t i, const Property& p, double v) const {
    if (!std::isfinite(v))
      throw IoError(file, record_text(e, i) + " has a non-finite coordinate (" + p.name + " = " + number_text(v) + ")");
  }
  // A list's count; a face's vertex_indices at most kMaxCorners.
  void list_count(const Element& e, std::uint64_t i, const Property& p, double n) const {
    if (!(n >= 0 && n == std::floor(n)) || (p.role == Role::Corners && n > kMaxCorners))
      throw IoError(file, record_text(e, i) + ": list " + in_quotes(p.name) + " has count " + number_text(n) +
                              (p.role == Role::Corners && n > kMaxCorners
                                   ? " (over the " + number_text(kMaxCorners) + " corners a face may have)"
                                   : ""));
  }
  void corner(const Element& e, std::uint64_t i, double v) const {
    if (!(v >= 0 && v < static_cast<double>(header.vertices) && v == std::floor(v)))
      throw IoError(file, record_text(e, i) + " names vertex " + number_text(v) + ", the file has " +
                              std::to_string(header.vertices));
  }
};

// A binary PLY's records: each list's count read and checked, coordinates and corners decoded
// and checked, everything else read past.
class BinaryWalker {
 public:
  BinaryWalker(const fs::path& file, const Header& h)
      : faults_{file, h},
        header_(h),
        in_(file, h.data_offset),
        swap_((h.format == Format::BigEndian) != (std::endian::native == std::endian::big)) {}

  void walk() {
    for (const Element& e : header_.elements) walk(e);
  }

 private:
  void walk(const Element& e) {
    const bool plain = std::all_of(e.properties.begin(), e.properties.end(),
                                   [](const Property& p) { return !p.is_list && p.role == Role::Plain; });
    if (plain) {  // fixed-size records with nothing to check: read past them whole
      std::uint64_t record = 0;
      for (const Property& p : e.properties) record += size_of(p.type);
      if (record == 0) return;
      const std::uint64_t got = in_.skip(e.count * record);  // fits: check_room
      if (got < e.count * record) faults_.ends("binary", e, got / record);
      return;
    }
    for (std::uint64_t i = 0; i < e.count; ++i)
      for (const Property& p : e.properties) {
        if (!p.is_list) {
          const unsigned char* b = take(e, i, size_of(p.type));
          if (p.role == Role::Coordinate) faults_.coordinate(e, i, p, decode(b, p.type));
          continue;
        }
        const double n = decode(take(e, i, size_of(p.count_type)), p.count_type);
        faults_.list_count(e, i, p, n);
        const auto items = static_cast<std::uint64_t>(n);  // < 2^32: an integer type's
        if (p.role == Role::Corners) {  // at most 1000 x 8 bytes: one take
          const std::size_t size = size_of(p.type);
          const unsigned char* b = take(e, i, static_cast<std::size_t>(items) * size);
          for (std::uint64_t k = 0; k < items; ++k) faults_.corner(e, i, decode(b + k * size, p.type));
        } else if (in_.skip(items * size_of(p.type)) < items * size_of(p.type)) {
          faults_.ends("binary", e, i);
        }
      }
  }

  const unsigned char* take(const Element& e, std::uint64_t i, std::size_t n) {
    const unsigned char* b = in_.take(n);
    if (!b) faults_.ends("binary", e, i);
    return b;
  }

  // The value of type t at b, in the file's byte order.
  double decode(const unsigned char* b, Type t) const {
    switch (t) {
      case Type::Int8: return static_cast<std::int8_t>(b[0]);
      case Type::UInt8: return b[0];
      case Type::Int16: return std::bit_cast<std::int16_t>(load<std::uint16_t>(b));
      case Type::UInt16: return load<std::uint16_t>(b);
      case Type::Int32: return std::bit_cast<std::int32_t>(load<std::uint32_t>(b));
      case Type::UInt32: return load<std::uint32_t>(b);
      case Type::Float32: return std::bit_cast<float>(load<std::uint32_t>(b));
      case Type::Float64: return std::bit_cast<double>(load<std::uint64_t>(b));
    }
    return 0;
  }

  // An unsigned integer of the file's byte order: one load and, where the orders differ, one swap.
  template <class U>
  U load(const unsigned char* b) const {
    U u;
    std::memcpy(&u, b, sizeof u);
    if (!swap_) return u;
    if constexpr (sizeof u == 2) return __builtin_bswap16(u);
    else if constexpr (sizeof u == 4) return __builtin_bswap32(u);
    else return __builtin_bswap64(u);
  }

  Faults faults_;
  const Header& header_;
  ChunkReader in_;
  bool swap_;  // the file's byte order is not this machine's
};

// An ASCII PLY's records as whitespace-separated tokens (assimp wants one record a line; tokens
// are enough to know what it will find): every value a number, lists as they count.
class AsciiWalker {
 public:
  AsciiWalker(const fs::path& file, const Header& h) : faults_{file, h}, file_(file), header_(h), in_(file, h.data_offset) {}

  void walk() {
    for (const Element& e : header_.elements)
      for (std::uint64_t i = 0; !e.properties.empty() && i < e.count; ++i)
        for (const Property& p : e.properties) {
          if (!p.is_list) {
            const double v = number(e, i);
            if (p.role == Role::Coordinate) faults_.coordinate(e, i, p, v);
            continue;
          }
          const double n = number(e, i);
          faults_.list_count(e, i, p, n);
          // A count past the file's tokens stops at its end: cap it where the cast is defined.
          const auto items = static_cast<std::uint64_t>(std::min(n, 1e18));
          for (std::uint64_t k = 0; k < items; ++k) {
            const double v = number(e, i);
            if (p.role == Role::Corners) faults_.corner(e, i, v);
          }
        }
  }

 private:
  // The next value, in record i of e.
  double number(const Element& e, std::uint64_t i) {
    const std::string_view t = in_.token();
    if (t.empty()) faults_.ends("ASCII", e, i);
    const std::optional<double> v = parse_number(t);
    if (!v) throw IoError(file_, record_text(e, i) + ": " + in_quotes(t) + " is not a number");
    return *v;
  }

  Faults faults_;
  const fs::path& file_;
  const Header& header_;
  ChunkReader in_;
};

}  // namespace

void check_ply(const fs::path& file, const ReadPolicy& policy) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file, "cannot open it");
  std::string head(kHeaderLimit, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  // assimp also takes "PLY" or "Ply": such a file is refused here, not read unchecked.
  if (!boost::algorithm::iequals(head.substr(0, 3), "ply")) return;  // not a PLY: its own reader judges it
  if (head.rfind("ply", 0) != 0) throw IoError(file, "the first line begins '" + head.substr(0, 3) + "', not 'ply' (lower case)");
  std::error_code ec;
  const std::uint64_t size = fs::file_size(file, ec);
  if (ec) throw IoError(file, "cannot read its size (" + ec.message() + ")");
  const Header header = HeaderParser{file, {}, false}.parse(head, std::max<std::uint64_t>(size, head.size()));
  // Cheap checks first: a header that lies is refused before a byte of its records is read.
  check_room(file, header, size);
  check_memory(file, header, policy);
  if (header.format == Format::Ascii) AsciiWalker(file, header).walk();
  else BinaryWalker(file, header).walk();
}

}  // namespace cs::io
