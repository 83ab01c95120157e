#include "cs/io/grid_data.h"

#include <cmath>
#include <fstream>

#include "cs/io/file_extension.h"
#include "cs/io/io_error.h"
#include "byte_stream.h"
#include "cs/io/isolated_read.h"
#include "grid_limits.h"

namespace cs::io {

const GridArray* GridData::find(const std::string& name) const {
  for (const GridArray& a : arrays)
    if (a.name == name) return &a;
  return nullptr;
}

const GridArray* GridData::vectors() const {
  if (const GridArray* a = find(active_vectors); a && a->components == 3) return a;
  for (const GridArray& a : arrays)
    if (a.components == 3) return &a;
  return nullptr;
}

const GridArray* GridData::mask() const {
  for (const char* name : {"mask", "vtkValidPointMask"})
    if (const GridArray* a = find(name); a && a->components == 1) return a;
  return nullptr;
}

void check_grid(const GridData& g, const std::filesystem::path& file) {
  for (int a = 0; a < 3; ++a)
    if (g.dims[a] < 1) throw IoError(file, "a grid dimension is " + std::to_string(g.dims[a]));
  for (int a = 0; a < 3; ++a) {
    const auto& x = g.axes[static_cast<std::size_t>(a)];
    if (x.empty()) {
      limits::check_spacing(file, a, g.spacing[a]);
      if (!std::isfinite(g.origin[a])) throw IoError(file, "the origin on axis " + std::to_string(a) + " is not finite");
      continue;
    }
    if (x.size() != static_cast<std::size_t>(g.dims[a]))
      throw IoError(file, "axis " + std::to_string(a) + " has " + std::to_string(x.size()) + " coordinates for " +
                              std::to_string(g.dims[a]) + " samples");
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!std::isfinite(x[i]) || (i > 0 && !(x[i] > x[i - 1])))
        throw IoError(file, "the coordinates of axis " + std::to_string(a) + " do not increase strictly");
  }
  for (const GridArray& a : g.arrays)
    if (a.values.size() != g.points() * static_cast<std::size_t>(a.components))
      throw IoError(file, "array '" + a.name + "' has " + std::to_string(a.values.size()) + " values for " +
                              std::to_string(g.points()) + " points of " + std::to_string(a.components));
}

void check_readable_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw IoError(file, "no such file");
  if (std::filesystem::is_directory(file, ec)) throw IoError(file, "is a directory");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw IoError(file, "cannot be read: " + ec.message());
  if (size == 0) throw IoError(file, "is empty");
}

std::string read_file_bytes(const std::filesystem::path& file, const ReadPolicy& policy) {
  check_readable_file(file);
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  check_budget(file, "the whole file", static_cast<double>(size), policy);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file, "cannot be opened for reading");
  std::string bytes(size, '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) throw IoError(file, "cannot be read");
  return bytes;
}

bool is_grid_file(const std::filesystem::path& file) {
  const std::string e = lower_extension(file);
  return e == ".vti" || e == ".vtk" || e == ".nrrd" || e == ".nhdr";
}

namespace {

// teem parses an NRRD in a child process (io::read_isolated); the grid comes back as bytes.
// (Our own VTI and legacy VTK readers are fuzzed and run here.)
GridData read_nrrd_isolated(const std::filesystem::path& file, const ReadPolicy& policy) {
  check_readable_file(file);
  IsolationLimits limits = isolation_limits(file, policy);
  limits.seconds = reading_seconds(nrrd_bytes_to_read(file, policy));  // a .nhdr's data is in other files
  const std::string sent = read_isolated(file, "teem (NRRD)", limits, [&](ChildReport&) {
    const GridData g = read_nrrd(file, policy);
    std::string out;
    bytes::put(out, g.dims);
    bytes::put(out, g.origin);
    bytes::put(out, g.spacing);
    for (const std::vector<double>& axis : g.axes) bytes::put_vector(out, axis);
    bytes::put_string(out, g.active_vectors);
    bytes::put_string(out, g.active_scalars);
    bytes::put<std::uint64_t>(out, g.arrays.size());
    for (const GridArray& a : g.arrays) {
      bytes::put_string(out, a.name);
      bytes::put(out, a.components);
      bytes::put_vector(out, a.values);
    }
    return out;
  });
  bytes::Reader in(file, sent);
  GridData g;
  g.dims = in.get<glm::ivec3>();
  g.origin = in.get<core::Vec3>();
  g.spacing = in.get<core::Vec3>();
  for (std::vector<double>& axis : g.axes) axis = in.get_vector<double>();
  g.active_vectors = in.get_string();
  g.active_scalars = in.get_string();
  const auto count = in.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < count; ++i) {
    GridArray a;
    a.name = in.get_string();
    a.components = in.get<int>();
    a.values = in.get_vector<float>();
    g.arrays.push_back(std::move(a));
  }
  check_grid(g, file);  // what every reader promises, checked again on this side
  return g;
}

}  // namespace

GridData read_grid(const std::filesystem::path& file, const ReadPolicy& policy) {
  const std::string e = lower_extension(file);
  if (e == ".vti") return read_vti(file, policy);
  if (e == ".vtk") return read_vtk_legacy_grid(file, policy);
  if (e == ".nrrd" || e == ".nhdr") return read_nrrd_isolated(file, policy);
  throw IoError(file, "is not a grid format cycleshade reads (.vti, .vtk, .nrrd, .nhdr)");
}

}  // namespace cs::io
