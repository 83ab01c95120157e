// NRRD (.nrrd, and .nhdr with detached raw or gzip data) through teem, the format's reference
// implementation: it parses the header, finds and decodes the data and reports what is wrong.
// A leading axis of 2..4 elements is the components of a vector (kinds "vector",
// "3-vector", ...); the three spatial axes follow. Spacing comes from the space directions
// when given (axis-aligned only), else from the spacings, else 1.
#include <cmath>
#include <memory>

#include <teem/nrrd.h>

#include "cs/io/grid_data.h"
#include "cs/io/io_error.h"

namespace cs::io {
namespace {

struct NrrdDeleter {
  void operator()(Nrrd* n) const { nrrdNuke(n); }
};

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

}  // namespace

GridData read_nrrd(const std::filesystem::path& file) {
  check_readable_file(file);  // the same errors as every reader for missing or empty files
  std::unique_ptr<Nrrd, NrrdDeleter> n(nrrdNew());
  if (nrrdLoad(n.get(), file.c_str(), nullptr)) throw IoError(file, "is not a readable NRRD: " + teem_error());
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
    if (n->axis[a].size > 100000) throw IoError(file, "has an absurd axis size");
    g.dims[static_cast<int>(s)] = static_cast<int>(n->axis[a].size);
    double spacing = n->axis[a].spacing;
    if (n->spaceDim > 0) {
      // Axis-aligned space directions only: their length is the spacing.
      double len2 = 0;
      int nonzero = 0;
      for (unsigned c = 0; c < n->spaceDim; ++c) {
        const double d = n->axis[a].spaceDirection[c];
        if (std::isnan(d)) continue;
        len2 += d * d;
        if (d != 0) ++nonzero;
      }
      if (nonzero > 1) throw IoError(file, "has rotated space directions, which are not supported");
      if (len2 > 0) spacing = std::sqrt(len2);
      if (s < n->spaceDim && !std::isnan(n->spaceOrigin[s])) g.origin[static_cast<int>(s)] = n->spaceOrigin[s];
    }
    g.spacing[static_cast<int>(s)] = std::isfinite(spacing) && spacing > 0 ? spacing : 1.0;
  }
  GridArray a{file.stem().string(), components, {}};
  const std::size_t count = nrrdElementNumber(n.get());
  if (n->type == nrrdTypeBlock || n->type == nrrdTypeUnknown) throw IoError(file, "has a type that is not a number");
  a.values.resize(count);
  for (std::size_t i = 0; i < count; ++i) a.values[i] = static_cast<float>(nrrdDLookup[n->type](n->data, i));
  if (vector) g.active_vectors = a.name;
  else g.active_scalars = a.name;
  g.arrays.push_back(std::move(a));
  check_grid(g, file);
  return g;
}

}  // namespace cs::io
