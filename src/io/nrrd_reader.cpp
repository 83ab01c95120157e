// NRRD (.nrrd, and .nhdr with detached raw or gzip data) through teem, the format's reference
// implementation: it parses the header, finds and decodes the data and reports what is wrong.
// A leading axis of 2..4 elements is the components of a vector (kinds "vector",
// "3-vector", ...); the three spatial axes follow. Spacing comes from the space directions
// when given (axis-aligned only), else from the spacings, else 1.
//
// A header is hostile until checked: before teem opens anything we read the header's text
// ourselves for the files it names ("data file:" with one name, LIST, or a %d pattern) and
// keep them in its folder (resolve_reference); teem then reads the header alone (skipData)
// and the sizes it gives are held against the room the data has and the memory budget
// before teem reads the data for real.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <vector>

#include <teem/nrrd.h>

#include "cs/io/grid_data.h"
#include "cs/io/io_error.h"
#include "grid_limits.h"

namespace cs::io {
namespace {

namespace fs = std::filesystem;

struct NrrdDeleter {
  void operator()(Nrrd* n) const { nrrdNuke(n); }
};
struct NioDeleter {
  void operator()(NrrdIoState* n) const { nrrdIoStateNix(n); }
};

// The most header text read (a LIST of 100000 names fits), and the most files a pattern
// may name.
constexpr std::size_t kMaxHeaderBytes = std::size_t{16} << 20;
constexpr long long kMaxDataFiles = limits::kMaxAxisSamples;

std::string teem_error() {
  char* e = biffGetDone(NRRD);
  std::string s = e ? e : "unknown error";
  free(e);  // NOLINT: biff allocates with malloc
  // teem's messages are several lines, innermost last: keep the last, most specific line.
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  const auto nl = s.rfind('\n');
  if (nl != std::string::npos) s = s.substr(nl + 1);
  // "[nrrd] _nrrdReadData: message": drop the library's tag and function name.
  if (const auto tag = s.find("] "); tag != std::string::npos) s = s.substr(tag + 2);
  if (const auto colon = s.find(": "); colon != std::string::npos && s.find(' ') > colon) s = s.substr(colon + 2);
  return s;
}

// teem's test for the pattern form of "data file": the first '%' that is not "%%" is
// followed by digits and 'd' (_nrrdContainsPercentThisAndMore).
bool is_pattern(const std::string& s) {
  std::size_t at = 0;
  while (true) {
    at = s.find('%', at);
    if (at == std::string::npos || at + 1 >= s.size()) return false;
    if (s[at + 1] != '%') break;
    at += 2;
  }
  std::size_t e = at + 1;
  while (e < s.size() && std::isdigit(static_cast<unsigned char>(s[e]))) ++e;
  return e < s.size() && s[e] == 'd';
}

// The name a pattern gives number `i` (as sprintf would, without handing it the pattern).
// Throws for a pattern sprintf could be made to misread: a second conversion, or a width
// over 20.
std::string pattern_name(const fs::path& file, const std::string& pattern, long long i) {
  std::string out;
  bool converted = false;
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    if (pattern[k] != '%') {
      out += pattern[k];
      continue;
    }
    if (k + 1 < pattern.size() && pattern[k + 1] == '%') {
      out += '%';
      ++k;
      continue;
    }
    std::size_t e = k + 1;
    while (e < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[e]))) ++e;
    const std::string width = pattern.substr(k + 1, e - k - 1);
    if (converted || e >= pattern.size() || pattern[e] != 'd' || width.size() > 2 || (!width.empty() && std::stoi(width) > 20))
      throw IoError(file, "data file pattern '" + pattern + "' is not a name with one %d or %0Nd (N at most 20)");
    char number[48];
    if (width.empty()) std::snprintf(number, sizeof number, "%lld", i);
    else if (width[0] == '0') std::snprintf(number, sizeof number, "%0*lld", std::stoi(width), i);
    else std::snprintf(number, sizeof number, "%*lld", std::stoi(width), i);
    out += number;
    converted = true;
    k = e;
  }
  return out;
}

// The names a pattern gives from `lo` to `hi` by `step`, as teem counts them (none for a
// step that never gets there: teem refuses it).
std::vector<std::string> pattern_names(const fs::path& file, const std::string& pattern, int lo, int hi, int step) {
  std::vector<std::string> names;
  if (step == 0 || (static_cast<long long>(hi) - lo) * step < 0) return names;
  const long long count = (static_cast<long long>(hi) - lo) / step + 1;
  if (count > kMaxDataFiles)
    throw IoError(file, "data file pattern '" + pattern + "' names " + std::to_string(count) + " files (at most " +
                            std::to_string(kMaxDataFiles) + ")");
  for (long long i = 0, k = lo; i < count; ++i, k += step) names.push_back(pattern_name(file, pattern, k));
  return names;
}

// What the header's text says before teem reads it.
struct HeaderText {
  bool nrrd = false;                 // starts with the NRRD magic (else teem reads another format)
  std::vector<std::string> data_files;  // as the header writes them: one, a LIST, or a pattern's
  std::size_t data_at = 0;           // attached data: where it starts (after the empty line)
};

// Reads the header's lines up to the empty line that ends it (or the file's end), and the
// names of its "data file" field ("datafile", "data_file": spaces and underscores do not
// count, nor case), each kept in the header's folder unless the policy allows otherwise.
HeaderText read_header_text(const fs::path& file, const ReadPolicy& policy) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  std::string text(std::min<std::size_t>(kMaxHeaderBytes, fs::file_size(file, ec)), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  HeaderText h;
  h.nrrd = text.rfind("NRRD", 0) == 0;
  if (!h.nrrd) return h;
  std::size_t at = 0;
  bool ended = false;
  const auto next_line = [&](std::string& line) {
    if (at >= text.size()) return false;
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos && text.size() == kMaxHeaderBytes)
      throw IoError(file, "has a header longer than " + memory_size_text(kMaxHeaderBytes));
    line = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    at = end == std::string::npos ? text.size() : end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  std::string line;
  (void)next_line(line);  // the magic
  while (!ended && next_line(line)) {
    if (line.empty()) {
      ended = true;
      h.data_at = at;
      break;
    }
    if (line[0] == '#') continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos || (colon + 1 < line.size() && line[colon + 1] == '=')) continue;  // key:=value
    std::string key;
    for (const char c : line.substr(0, colon))
      if (c != ' ' && c != '\t' && c != '_') key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (key != "datafile") continue;
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    if (is_pattern(value)) {
      // "slice%03d.raw <min> <max> <step> [<subdim>]"
      const std::string pattern = value.substr(0, value.find_first_of(" \t"));
      // The pattern's folder first (the pattern as a name leads where its folder does), then
      // each name (a link among them may lead out).
      (void)resolve_reference(file, pattern, "data file pattern", policy);
      int lo = 0, hi = 0, step = 0;
      if (std::sscanf(value.c_str() + pattern.size(), "%d %d %d", &lo, &hi, &step) == 3)
        h.data_files = pattern_names(file, pattern, lo, hi, step);
      // else teem says what is wrong with it
    } else if (value.rfind("LIST", 0) == 0) {
      // The names are the lines after this one, to the end of the file.
      while (next_line(line))
        if (!line.empty()) h.data_files.push_back(line);
      ended = true;
    } else {
      h.data_files.push_back(value);
    }
  }
  for (const std::string& name : h.data_files) (void)resolve_reference(file, name, "data file", policy);
  return h;
}

// The data files teem took from the header (as written; none: the data is attached), each
// kept in the header's folder again, in case teem read a field our reading did not see.
std::vector<std::string> teem_data_files(const fs::path& file, const NrrdIoState& nio, const ReadPolicy& policy) {
  std::vector<std::string> names;
  if (nio.dataFNFormat) {
    (void)resolve_reference(file, nio.dataFNFormat, "data file pattern", policy);
    names = pattern_names(file, nio.dataFNFormat, nio.dataFNMin, nio.dataFNMax, nio.dataFNStep);
  } else {
    for (unsigned i = 0; i < nio.dataFNArr->len; ++i) names.emplace_back(nio.dataFN[i]);
  }
  for (const std::string& name : names) (void)resolve_reference(file, name, "data file", policy);
  return names;
}

}  // namespace

double nrrd_bytes_to_read(const std::filesystem::path& file, const ReadPolicy& policy) {
  std::error_code ec;
  double bytes = static_cast<double>(fs::file_size(file, ec));
  for (const std::string& name : read_header_text(file, policy).data_files) {
    const auto size = fs::file_size(resolve_reference(file, name, "data file", policy), ec);
    if (!ec) bytes += static_cast<double>(size);
  }
  return bytes;
}

GridData read_nrrd(const std::filesystem::path& file, const ReadPolicy& policy) {
  check_readable_file(file);  // the same errors as every reader for missing or empty files
  const HeaderText text = read_header_text(file, policy);  // throws for a data file outside
  // An absolute name: teem finds relative data files from the header's folder only when it
  // knows one.
  const std::string path = fs::absolute(file).string();

  // The header alone first: what it claims is checked before anything is allocated for it.
  std::unique_ptr<Nrrd, NrrdDeleter> header(nrrdNew());
  std::unique_ptr<NrrdIoState, NioDeleter> nio(nrrdIoStateNew());
  nio->skipData = AIR_TRUE;
  if (nrrdLoad(header.get(), path.c_str(), nio.get())) throw IoError(file, "is not a readable NRRD: " + teem_error());
  const std::vector<std::string> names = teem_data_files(file, *nio, policy);
  if (header->dim > 4)
    throw IoError(file, "has " + std::to_string(header->dim) + " axes (a grid has 3, a vector grid 4 with the components first)");
  std::vector<long long> sizes;
  double elements = 1;
  for (unsigned a = 0; a < header->dim; ++a) {
    limits::check_axis(file, static_cast<int>(a), static_cast<long long>(header->axis[a].size));
    sizes.push_back(static_cast<long long>(header->axis[a].size));
    elements *= static_cast<double>(header->axis[a].size);
  }
  if (header->type == nrrdTypeBlock || header->type == nrrdTypeUnknown) throw IoError(file, "has a type that is not a number");
  const double element_size = static_cast<double>(nrrdTypeSize[header->type]);
  const double bytes = elements * element_size;
  {
    // The room the data has: the data files' sizes, or what follows the header.
    double room = 0;
    std::error_code ec;
    if (!names.empty()) {
      for (const std::string& name : names) {
        const fs::path data = fs::path(name).is_absolute() ? fs::path(name) : file.parent_path() / name;
        const auto size = fs::file_size(data, ec);
        room += ec ? 0.0 : static_cast<double>(size);
      }
    } else {
      const auto size = fs::file_size(file, ec);
      room = ec ? 0.0 : static_cast<double>(size) - static_cast<double>(text.data_at);
    }
    const std::string where = names.empty() ? "the file has" : names.size() == 1 ? "the data file has"
                                                                                : "the " + std::to_string(names.size()) + " data files have";
    const std::string claim = limits::dims_text(sizes) + " samples of " +
                              std::to_string(static_cast<int>(element_size)) + " bytes";
    // ASCII takes 2 characters a value at least, hex 2 a byte; gzip inflates at most
    // kMaxInflateRatio:1; bzip2 has no such bound, the budget alone limits it.
    if (nio->encoding == nrrdEncodingRaw) limits::check_room(file, claim, bytes, room, "", where);
    else if (nio->encoding == nrrdEncodingHex) limits::check_room(file, claim + " in hex", 2 * bytes, room, "", where);
    else if (nio->encoding == nrrdEncodingAscii)
      limits::check_room(file, claim + " in ASCII, 2 characters a value", 2 * elements, room + 1, "", where);
    else if (nio->encoding == nrrdEncodingGzip)
      limits::check_room(file, claim, bytes, room * limits::kMaxInflateRatio, "", where);
  }
  // teem's copy and our floats, both held until we return.
  limits::Budget budget(file, policy);
  budget.take("the data (" + limits::dims_text(sizes) + " samples of " +
                  airEnumStr(nrrdType, header->type) + ")",
              bytes + elements * sizeof(float));

  std::unique_ptr<Nrrd, NrrdDeleter> n(nrrdNew());
  if (nrrdLoad(n.get(), path.c_str(), nullptr)) throw IoError(file, "is not a readable NRRD: " + teem_error());
  if (n->dim != header->dim || n->type != header->type || nrrdElementNumber(n.get()) != nrrdElementNumber(header.get()))
    throw IoError(file, "changed while it was read");
  const unsigned dim = n->dim;
  const bool vector = dim == 4 || (dim == 3 && n->axis[0].size >= 2 && n->axis[0].size <= 4 &&
                                   nrrdKindSize(n->axis[0].kind) == n->axis[0].size && n->axis[0].size > 1);
  if (dim < (vector ? 3u : 1u) || dim > (vector ? 4u : 3u))
    throw IoError(file, "has " + std::to_string(dim) + " axes (a grid has 3, a vector grid 4 with the components first)");
  const unsigned first = vector ? 1 : 0;
  const int components = vector ? static_cast<int>(n->axis[0].size) : 1;
  if (vector && (components < 2 || components > 4))
    throw IoError(file, "has " + std::to_string(components) + " components on its first axis (2 to 4 make a vector)");
  GridData g;
  g.dims = {1, 1, 1};
  for (unsigned a = first; a < dim; ++a) {
    const unsigned s = a - first;
    g.dims[static_cast<int>(s)] = static_cast<int>(n->axis[a].size);
    // NaN is teem's "not given": then 1. A given spacing or direction must be positive.
    double spacing = n->axis[a].spacing;
    if (n->spaceDim > 0) {
      // Axis-aligned space directions only: their length is the spacing.
      double len2 = 0;
      int nonzero = 0, given = 0;
      for (unsigned c = 0; c < n->spaceDim; ++c) {
        const double d = n->axis[a].spaceDirection[c];
        if (std::isnan(d)) continue;
        ++given;
        len2 += d * d;
        if (d != 0) ++nonzero;
      }
      if (nonzero > 1) throw IoError(file, "has rotated space directions, which are not supported");
      if (given > 0) spacing = std::sqrt(len2);
      if (s < n->spaceDim && !std::isnan(n->spaceOrigin[s])) g.origin[static_cast<int>(s)] = n->spaceOrigin[s];
    }
    if (std::isnan(spacing)) spacing = 1.0;
    limits::check_spacing(file, static_cast<int>(s), spacing);
    g.spacing[static_cast<int>(s)] = spacing;
  }
  GridArray a{file.stem().string(), components, {}};
  const std::size_t count = nrrdElementNumber(n.get());
  a.values.resize(count);
  for (std::size_t i = 0; i < count; ++i) a.values[i] = static_cast<float>(nrrdDLookup[n->type](n->data, i));
  if (vector) g.active_vectors = a.name;
  else g.active_scalars = a.name;
  g.arrays.push_back(std::move(a));
  check_grid(g, file);
  return g;
}

}  // namespace cs::io
