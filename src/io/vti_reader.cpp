// VTK XML ImageData (.vti): ascii, inline base64 ("binary") and appended (raw or base64)
// arrays, uncompressed or zlib-compressed, UInt32 or UInt64 headers, either byte order.
// The XML part is parsed by pugixml; appended raw data is not XML, so the document is cut
// before <AppendedData> and its bytes are read by offset.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include <pugixml.hpp>
#include <zlib.h>

#include "cs/io/grid_data.h"
#include "cs/io/io_error.h"
#include "grid_limits.h"

namespace cs::io {
namespace {

struct Layout {
  bool big_endian = false;
  bool header64 = false;
  bool zlib = false;
};

class VtiReader {
 public:
  VtiReader(std::filesystem::path file, std::string bytes, const ReadPolicy& policy)
      : file_(std::move(file)), bytes_(std::move(bytes)), budget_(file_, policy) {}

  GridData read() {
    const std::size_t appended = bytes_.find("<AppendedData");
    budget_.take("the whole file and its XML", static_cast<double>(bytes_.size()) +
                                                  static_cast<double>(std::min(appended, bytes_.size())));
    std::string xml = bytes_.substr(0, appended);
    if (appended != std::string::npos) {
      xml += "</VTKFile>";
      locate_appended(appended);
    }
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size());
    if (!parsed) fail(std::string("is not valid XML: ") + parsed.description() + " at byte " + std::to_string(parsed.offset));
    const pugi::xml_node root = doc.child("VTKFile");
    if (!root) fail("is not a VTK XML file (no <VTKFile>)");
    if (std::string(root.attribute("type").as_string()) != "ImageData")
      fail(std::string("holds a VTK ") + root.attribute("type").as_string("(no type)") + ", not ImageData");
    layout_.big_endian = std::string(root.attribute("byte_order").as_string("LittleEndian")) == "BigEndian";
    const std::string header = root.attribute("header_type").as_string("UInt32");
    if (header != "UInt32" && header != "UInt64") fail("header_type " + header + " is not UInt32 or UInt64");
    layout_.header64 = header == "UInt64";
    const std::string compressor = root.attribute("compressor").as_string("");
    if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
      fail("compressor " + compressor + " is not supported (only vtkZLibDataCompressor)");
    layout_.zlib = !compressor.empty();

    const pugi::xml_node image = root.child("ImageData");
    if (!image) fail("has no <ImageData>");
    GridData g;
    const std::vector<double> extent = numbers(image.attribute("WholeExtent").as_string(""), 6, "WholeExtent");
    for (int a = 0; a < 3; ++a) {
      const double n = extent[2 * a + 1] - extent[2 * a] + 1;
      if (!(n >= 1 && n <= limits::kMaxAxisSamples)) fail("WholeExtent gives " + std::to_string(n) + " samples on an axis");
      g.dims[a] = static_cast<int>(n);
    }
    dims_ = g.dims;
    const std::vector<double> origin = numbers(image.attribute("Origin").as_string("0 0 0"), 3, "Origin");
    const std::vector<double> spacing = numbers(image.attribute("Spacing").as_string("1 1 1"), 3, "Spacing");
    for (int a = 0; a < 3; ++a) {
      g.spacing[a] = spacing[static_cast<std::size_t>(a)];
      // Extent indices start anywhere: the first sample sits at origin + start * spacing.
      g.origin[a] = origin[static_cast<std::size_t>(a)] + extent[2 * a] * g.spacing[a];
    }
    if (const char* d = image.attribute("Direction").as_string(nullptr)) {
      const std::vector<double> m = numbers(d, 9, "Direction");
      for (int i = 0; i < 9; ++i)
        if (std::abs(m[static_cast<std::size_t>(i)] - (i % 4 == 0 ? 1.0 : 0.0)) > 1e-9)
          fail("has a rotated grid (Direction is not the identity), which is not supported");
    }
    const pugi::xml_node piece = image.child("Piece");
    if (!piece) fail("has no <Piece>");
    if (piece.next_sibling("Piece")) fail("has several pieces (one piece covering the WholeExtent is read)");
    if (numbers(piece.attribute("Extent").as_string(""), 6, "Piece Extent") != extent)
      fail("its piece does not cover the WholeExtent");
    const pugi::xml_node point_data = piece.child("PointData");
    g.active_vectors = point_data.attribute("Vectors").as_string("");
    g.active_scalars = point_data.attribute("Scalars").as_string("");
    for (const pugi::xml_node array : point_data.children("DataArray")) g.arrays.push_back(read_array(array, g.points()));
    check_grid(g, file_);
    return g;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw IoError(file_, what); }

  std::vector<double> numbers(const std::string& text, std::size_t count, const std::string& what) const {
    std::istringstream in(text);
    std::vector<double> v;
    double x;
    while (v.size() <= count && in >> x) v.push_back(x);
    if (v.size() != count || !(in >> std::ws).eof()) fail(what + " must be " + std::to_string(count) + " numbers");
    for (double y : v)
      if (!std::isfinite(y)) fail(what + " is not finite");
    return v;
  }

  // <AppendedData encoding="raw|base64"> then whitespace, '_', then the data.
  void locate_appended(std::size_t tag) {
    const std::size_t close = bytes_.find('>', tag);
    if (close == std::string::npos) fail("ends inside <AppendedData>");
    const std::string head = bytes_.substr(tag, close - tag);
    appended_base64_ = head.find("base64") != std::string::npos;
    const std::size_t mark = bytes_.find('_', close);
    if (mark == std::string::npos) fail("has no '_' starting its appended data");
    appended_at_ = mark + 1;
    appended_end_ = bytes_.size();
    if (appended_base64_) {
      const std::size_t end = bytes_.find("</AppendedData>", appended_at_);
      if (end != std::string::npos) appended_end_ = end;
    }
  }

  std::size_t header_word() const { return layout_.header64 ? 8 : 4; }

  std::uint64_t unsigned_at(const std::string& b, std::size_t at, std::size_t size) const {
    if (at > b.size() || b.size() - at < size) fail("data ends inside an array header (truncated?)");
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const auto byte = static_cast<unsigned char>(b[at + (layout_.big_endian ? i : size - 1 - i)]);
      v = (v << 8) | byte;
    }
    return v;
  }

  // The array's uncompressed bytes from a binary block: header then data, raw or zlib.
  // `next` gives `n` more bytes of the block's stream (raw: from the file; base64: decoded).
  template <class Next>
  std::string block_bytes(Next&& next, std::size_t expected) const {
    const std::size_t w = header_word();
    if (!layout_.zlib) {
      const std::string h = next(w);
      const std::uint64_t n = unsigned_at(h, 0, w);
      if (n != expected) fail("an array holds " + std::to_string(n) + " bytes where its extent needs " + std::to_string(expected));
      return next(static_cast<std::size_t>(n));
    }
    const std::string h0 = next(3 * w);
    const std::uint64_t blocks = unsigned_at(h0, 0, w), block_size = unsigned_at(h0, w, w), last = unsigned_at(h0, 2 * w, w);
    if (blocks > (std::uint64_t{1} << 32) || block_size > (std::uint64_t{1} << 32)) fail("an absurd compression header");
    const std::uint64_t total = blocks == 0 ? 0 : (blocks - 1) * block_size + (last == 0 ? block_size : last);
    if (total != expected) fail("an array holds " + std::to_string(total) + " bytes where its extent needs " + std::to_string(expected));
    const std::string sizes = next(static_cast<std::size_t>(blocks) * w);
    std::string out;
    out.reserve(static_cast<std::size_t>(total));
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::uint64_t csize = unsigned_at(sizes, static_cast<std::size_t>(b) * w, w);
      const std::string compressed = next(static_cast<std::size_t>(csize));
      uLongf size = static_cast<uLongf>(b + 1 == blocks && last != 0 ? last : block_size);
      std::string plain(size, '\0');
      if (uncompress(reinterpret_cast<Bytef*>(plain.data()), &size, reinterpret_cast<const Bytef*>(compressed.data()),
                     static_cast<uLong>(compressed.size())) != Z_OK ||
          size != plain.size())
        fail("a zlib block does not decompress (corrupt or truncated data)");
      out += plain;
    }
    return out;
  }

  GridArray read_array(const pugi::xml_node& node, std::size_t points) {
    GridArray a;
    a.name = node.attribute("Name").as_string("");
    a.components = node.attribute("NumberOfComponents").as_int(1);
    if (a.components < 1 || a.components > 16) fail("array '" + a.name + "' has a bad NumberOfComponents");
    const std::string type = node.attribute("type").as_string("");
    const std::size_t size = type_size(type);
    if (size == 0) fail("array '" + a.name + "' has an unknown type '" + type + "'");
    const std::size_t count = points * static_cast<std::size_t>(a.components);
    const std::string format = node.attribute("format").as_string("ascii");
    if (format != "ascii" && format != "binary" && format != "appended")
      fail("array '" + a.name + "' has an unknown format '" + format + "'");
    // What the extent claims against the room the file has for it, and the budget, before
    // anything is allocated: an ASCII value takes 2 characters at least, base64 gives 3 bytes
    // for 4, zlib inflates at most kMaxInflateRatio:1.
    const double need = static_cast<double>(count) * static_cast<double>(size);
    const std::string claim = limits::dims_text({dims_.x, dims_.y, dims_.z}) + " points of " +
                              std::to_string(a.components) + " " + type + " in array '" + a.name + "'";
    const char* text = node.text().as_string("");
    long long offset = -1;
    double room = 0;
    if (format == "ascii") {
      room = (static_cast<double>(std::strlen(text)) / 2 + 1) * static_cast<double>(size);
    } else if (format == "binary") {
      room = static_cast<double>(std::strlen(text)) * 0.75;
    } else {
      if (!appended_at_) fail("array '" + a.name + "' is appended but the file has no <AppendedData>");
      offset = node.attribute("offset").as_llong(-1);
      if (offset < 0) fail("array '" + a.name + "' has no offset");
      const double at = static_cast<double>(appended_at_) + static_cast<double>(offset);
      room = std::max(0.0, static_cast<double>(appended_end_) - at) * (appended_base64_ ? 0.75 : 1.0);
    }
    if (layout_.zlib && format != "ascii") room *= limits::kMaxInflateRatio;
    limits::check_room(file_, claim, need, room, "array '" + a.name + "' is shorter than its extent: ");
    // The floats are kept; the array's bytes (ASCII: none) live until they are converted.
    budget_.take("array '" + a.name + "' (" + claim.substr(0, claim.find(" in array")) + ")",
                 static_cast<double>(count) * sizeof(float), format == "ascii" ? 0.0 : need);
    if (format == "ascii") {
      // strtod, not a stream: it reads "nan" and "inf", which the field check then reports.
      const char* p = text;
      a.values.reserve(std::min<std::size_t>(count, std::strlen(p) / 2 + 1));
      while (a.values.size() < count) {
        char* end = nullptr;
        const double x = std::strtod(p, &end);
        if (end == p) break;
        a.values.push_back(static_cast<float>(x));
        p = end;
      }
      if (a.values.size() != count) fail("array '" + a.name + "' is shorter than its extent (truncated?)");
      return a;
    }
    std::string raw;
    if (format == "binary") raw = base64_stream(text, count * size);
    else raw = appended(static_cast<std::size_t>(offset), count * size);
    a.values.resize(count);
    for (std::size_t i = 0; i < count; ++i) a.values[i] = static_cast<float>(value(type, raw.data() + i * size));
    return a;
  }

  static std::size_t type_size(const std::string& t) {
    if (t == "Int8" || t == "UInt8") return 1;
    if (t == "Int16" || t == "UInt16") return 2;
    if (t == "Int32" || t == "UInt32" || t == "Float32") return 4;
    if (t == "Int64" || t == "UInt64" || t == "Float64") return 8;
    return 0;
  }

  template <class T>
  T load(const char* p) const {
    T v;
    std::memcpy(&v, p, sizeof v);
    if ((std::endian::native == std::endian::big) != layout_.big_endian) {
      auto* b = reinterpret_cast<unsigned char*>(&v);
      for (std::size_t i = 0; i < sizeof v / 2; ++i) std::swap(b[i], b[sizeof v - 1 - i]);
    }
    return v;
  }

  double value(const std::string& t, const char* p) const {
    if (t == "Float32") return load<float>(p);
    if (t == "Float64") return load<double>(p);
    if (t == "UInt8") return static_cast<unsigned char>(*p);
    if (t == "Int8") return static_cast<signed char>(*p);
    if (t == "Int16") return load<std::int16_t>(p);
    if (t == "UInt16") return load<std::uint16_t>(p);
    if (t == "Int32") return load<std::int32_t>(p);
    if (t == "UInt32") return load<std::uint32_t>(p);
    if (t == "Int64") return static_cast<double>(load<std::int64_t>(p));
    return static_cast<double>(load<std::uint64_t>(p));
  }

  // Bytes taken in order from [at, end) of a buffer, failing where it runs out.
  struct Cursor {
    const VtiReader& reader;
    std::string_view bytes;
    std::size_t at = 0;
    std::string operator()(std::size_t n) {
      if (bytes.size() - at < n) reader.fail("data is shorter than its extent (truncated?)");
      std::string s(bytes.substr(at, n));
      at += n;
      return s;
    }
  };

  std::string appended(std::size_t offset, std::size_t expected) const {
    const std::size_t at = appended_at_ + offset;
    if (at > appended_end_) fail("an array's offset lies beyond the end of the file (truncated?)");
    const std::string_view data = std::string_view(bytes_).substr(at, appended_end_ - at);
    if (!appended_base64_) return block_bytes(Cursor{*this, data}, expected);
    return base64_stream(data, expected);
  }

  // VTK writes the header and the data as one base64 stream when uncompressed, and as two
  // (header, then data) when compressed.
  std::string base64_stream(std::string_view text, std::size_t expected) const {
    const auto chars = [&](std::size_t bytes) { return 4 * ((bytes + 2) / 3); };
    std::string decoded;
    if (!layout_.zlib) {
      decoded = decode_base64(text);
    } else {
      const std::size_t w = header_word();
      const std::string_view trimmed = skip_space(text);
      const std::string first = decode_base64(trimmed.substr(0, std::min(trimmed.size(), chars(3 * w))));
      const std::uint64_t blocks = unsigned_at(first, 0, w);
      if (blocks > (std::uint64_t{1} << 24)) fail("an absurd compression header");
      const std::size_t header_chars = chars((3 + static_cast<std::size_t>(blocks)) * w);
      if (trimmed.size() < header_chars) fail("data ends inside an array header (truncated?)");
      decoded = decode_base64(trimmed.substr(0, header_chars)) + decode_base64(trimmed.substr(header_chars));
    }
    return block_bytes(Cursor{*this, decoded}, expected);
  }

  static std::string_view skip_space(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    return s.substr(i);
  }

  std::string decode_base64(std::string_view text) const {
    std::string out;
    out.reserve(text.size() / 4 * 3);
    std::uint32_t bits = 0;
    int have = 0;
    for (const char c : text) {
      int v;
      if (c >= 'A' && c <= 'Z') v = c - 'A';
      else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
      else if (c >= '0' && c <= '9') v = c - '0' + 52;
      else if (c == '+') v = 62;
      else if (c == '/') v = 63;
      else if (c == '=') { bits = 0; have = 0; continue; }  // padding ends a group
      else if (std::isspace(static_cast<unsigned char>(c))) continue;
      else fail("has a character that is not base64 in its data");
      bits = (bits << 6) | static_cast<std::uint32_t>(v);
      if ((have += 6) >= 8) {
        have -= 8;
        out.push_back(static_cast<char>((bits >> have) & 0xFF));
      }
    }
    return out;
  }

  std::filesystem::path file_;
  std::string bytes_;
  limits::Budget budget_;
  glm::ivec3 dims_{0};
  Layout layout_;
  std::size_t appended_at_ = 0, appended_end_ = 0;
  bool appended_base64_ = false;
};

}  // namespace

GridData read_vti(const std::filesystem::path& file, const ReadPolicy& policy) {
  return VtiReader(file, read_file_bytes(file, policy), policy).read();
}

}  // namespace cs::io
