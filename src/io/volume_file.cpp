#include "cs/io/volume_file.h"

#include <boost/algorithm/string/predicate.hpp>
#include <fcntl.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>

#include <nifti2_io.h>

#include "cs/io/file_extension.h"
#include "cs/io/grid_data.h"
#include "cs/io/io_error.h"
#include "byte_stream.h"
#include "cs/io/isolated_read.h"
#include "grid_limits.h"

namespace cs::io {
namespace fs = std::filesystem;
namespace {

bool is_nifti(const fs::path& file) {
  const std::string name = file.filename().string();
  return boost::algorithm::iends_with(name, ".nii") || boost::algorithm::iends_with(name, ".nii.gz");
}

// Sends stderr to /dev/null while it lives. File descriptor 2 is the process's: two loads
// on two threads (the viewer's worker, Python's) take turns, so neither restores the
// other's /dev/null as the "saved" stderr.
class QuietStderr {
 public:
  QuietStderr() : lock_(mutex()), saved_(::dup(STDERR_FILENO)) {
    std::fflush(stderr);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  int saved_;
};

struct NiftiDeleter {
  void operator()(nifti_image* n) const { nifti_image_free(n); }
};

double voxel(int datatype, const unsigned char* p) {
  const auto load = [p](auto v) {
    std::memcpy(&v, p, sizeof v);  // already in this machine's byte order
    return static_cast<double>(v);
  };
  switch (datatype) {
    case DT_UINT8: return load(std::uint8_t{});
    case DT_INT8: return load(std::int8_t{});
    case DT_INT16: return load(std::int16_t{});
    case DT_UINT16: return load(std::uint16_t{});
    case DT_INT32: return load(std::int32_t{});
    case DT_UINT32: return load(std::uint32_t{});
    case DT_INT64: return load(std::int64_t{});
    case DT_UINT64: return load(std::uint64_t{});
    case DT_FLOAT32: return load(float{});
    case DT_FLOAT64: return load(double{});
    default: return NAN;
  }
}

// A volume as the reader's child sends it back; the parent builds the ScalarVolume.
struct VolumeParts {
  glm::ivec3 dims{0};
  std::vector<float> values;
  glm::dmat4 to_world{1.0};
  double value_step = 0;
};

VolumeParts read_nifti_parts(const fs::path& file, const std::function<void(const std::string&)>& note,
                             const ReadPolicy& policy) {
  check_readable_file(file);  // missing or empty: the common messages, without reading it twice
  nifti_set_debug_level(0);
  std::unique_ptr<nifti_image, NiftiDeleter> header;
  {
    // libnifti prints its errors ("** ERROR: ...") whatever the debug level: they would be
    // a second line beside ours.
    const QuietStderr quiet;
    header.reset(nifti_image_read(file.c_str(), 0));
  }
  if (!header) throw IoError(file, "is not a readable NIfTI file (no valid NIfTI-1 or NIfTI-2 header)");
  const nifti_image& h = *header;
  switch (h.datatype) {
    case DT_UINT8: case DT_INT8: case DT_INT16: case DT_UINT16: case DT_INT32: case DT_UINT32:
    case DT_INT64: case DT_UINT64: case DT_FLOAT32: case DT_FLOAT64: break;
    default:
      throw IoError(file, "has datatype " + std::to_string(h.datatype) + " (" + nifti_datatype_string(h.datatype) +
                              "), not a scalar type this reader takes");
  }
  if (h.nx < 1 || h.ny < 1 || h.nz < 1)
    throw IoError(file, "has a dimension of " + std::to_string(std::min(h.nx, std::min(h.ny, h.nz))));
  if (h.nx < 2 || h.ny < 2 || h.nz < 2) throw IoError(file, "is not a 3D volume (a dimension of 1)");
  limits::check_axis(file, 0, h.nx);
  limits::check_axis(file, 1, h.ny);
  limits::check_axis(file, 2, h.nz);
  // The data is read here, not by nifti_image_load: that one turns NaNs into zeros unseen.
  const std::size_t count = static_cast<std::size_t>(h.nx) * h.ny * h.nz;
  // Data the file cannot hold fails before anything is allocated (gzip packs at most ~1032:1),
  // and so does data over the budget (the voxels as read, and as floats).
  const double bytes = static_cast<double>(count) * h.nbyper;
  std::error_code ec;
  const double on_disk = static_cast<double>(std::filesystem::file_size(h.iname, ec));
  const bool gz = nifti_is_gzfile(h.iname);
  const std::string claim = limits::dims_text({h.nx, h.ny, h.nz}) + " voxels of " + std::to_string(h.nbyper) + " bytes";
  limits::check_room(file, claim, bytes,
                     ec ? 0.0 : gz ? limits::kMaxInflateRatio * on_disk : on_disk - static_cast<double>(h.iname_offset),
                     "ends before its data does (truncated?): ",
                     gz ? "the file, inflated " + std::to_string(static_cast<int>(limits::kMaxInflateRatio)) + " times, has"
                        : "the file has");
  limits::Budget budget(file, policy);
  budget.take("the volume (" + claim + ")", bytes + static_cast<double>(count) * sizeof(float));
  std::vector<unsigned char> raw(count * static_cast<std::size_t>(h.nbyper));
  znzFile fp = znzopen(h.iname, "rb", gz);
  if (znz_isnull(fp)) throw IoError(file, std::string("its data file ") + h.iname + " cannot be opened");
  std::size_t got = 0;
  if (znzseek(fp, static_cast<znz_off_t>(h.iname_offset), SEEK_SET) >= 0) got = znzread(raw.data(), 1, raw.size(), fp);
  znzclose(fp);
  if (got < raw.size()) throw IoError(file, "ends before its data does (truncated?)");
  if (h.byteorder != nifti_short_order()) nifti_swap_Nbytes(static_cast<int64_t>(count), h.nbyper, raw.data());
  if (h.nt > 1 && note) note(std::to_string(h.nt) + " volumes in the file: the first is shown");
  const bool scaled = h.scl_slope != 0 && std::isfinite(h.scl_slope) && std::isfinite(h.scl_inter) &&
                      !(h.scl_slope == 1 && h.scl_inter == 0);
  std::vector<float> v(count);
  std::size_t nans = 0;
  for (std::size_t i = 0; i < count; ++i) {
    double x = voxel(h.datatype, raw.data() + i * static_cast<std::size_t>(h.nbyper));
    if (scaled) x = x * h.scl_slope + h.scl_inter;
    if (!std::isfinite(x)) ++nans;
    v[i] = static_cast<float>(x);
  }
  if (nans > 0) throw IoError(file, std::to_string(nans) + " voxels are NaN or infinite");
  // World = M (i, j, k, 1): the sform, else the qform, else voxel sizes (NIfTI's method 1).
  glm::dmat4 m(1.0);
  const nifti_dmat44* t = h.sform_code > 0 ? &h.sto_xyz : h.qform_code > 0 ? &h.qto_xyz : nullptr;
  if (t) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[c][r] = t->m[r][c];  // glm is column-major
  } else {
    m[0][0] = h.dx > 0 ? h.dx : 1;
    m[1][1] = h.dy > 0 ? h.dy : 1;
    m[2][2] = h.dz > 0 ? h.dz : 1;
  }
  VolumeParts parts;
  parts.dims = {static_cast<int>(h.nx), static_cast<int>(h.ny), static_cast<int>(h.nz)};
  parts.values = std::move(v);
  parts.to_world = m;
  if (scaled) parts.value_step = std::abs(h.scl_slope);  // integers scaled: their codes for the GPU
  return parts;
}

// libnifti parses the header in a child process (io::read_isolated), and the voxels are read
// there too: a header that crashes it, or data that runs past the budget, is one line here.
geom::ScalarVolume read_nifti(const fs::path& file, const std::function<void(const std::string&)>& note,
                              const ReadPolicy& policy) {
  check_readable_file(file);
  const std::string sent = read_isolated(
      file, "libnifti", isolation_limits(file, policy),
      [&](ChildReport& report) {
        const VolumeParts p = read_nifti_parts(file, [&](const std::string& n) { report.warning(n); }, policy);
        std::string out;
        out.reserve(p.values.size() * sizeof(float) + 256);
        bytes::put(out, p.dims);
        bytes::put_vector(out, p.values);
        bytes::put(out, p.to_world);
        bytes::put(out, p.value_step);
        return out;
      },
      {nullptr, note});
  bytes::Reader in(file, sent);
  const auto dims = in.get<glm::ivec3>();
  std::vector<float> values = in.get_vector<float>();
  const auto to_world = in.get<glm::dmat4>();
  const auto value_step = in.get<double>();
  try {
    geom::ScalarVolume volume(dims, std::move(values), to_world, file.stem().string());
    if (value_step > 0) volume.set_value_step(value_step);
    return volume;
  } catch (const std::invalid_argument& e) {
    throw IoError(file, e.what());
  }
}

geom::ScalarVolume from_grid(const fs::path& file, const ReadPolicy& policy) {
  const GridData g = read_grid(file, policy);
  const GridArray* a = g.find(g.active_scalars);
  if (!a || a->components != 1)
    for (const GridArray& x : g.arrays)
      if (x.components == 1 && x.name != "mask" && x.name != "vtkValidPointMask") {
        a = &x;
        break;
      }
  if (!a || a->components != 1) throw IoError(file, "has no scalar array (one component) in its point data");
  if (!g.axes[0].empty()) throw IoError(file, "is a rectilinear grid; volumes are read from regular grids");
  for (float x : a->values)
    if (!std::isfinite(x)) throw IoError(file, "scalar '" + a->name + "' has NaN or infinite values");
  glm::dmat4 m(1.0);
  m[0][0] = g.spacing.x, m[1][1] = g.spacing.y, m[2][2] = g.spacing.z;
  m[3] = glm::dvec4(g.origin, 1);
  try {
    return geom::ScalarVolume(g.dims, a->values, m, file.stem().string());
  } catch (const std::invalid_argument& e) {
    throw IoError(file, e.what());
  }
}

}  // namespace

geom::ScalarVolume read_raw_volume(const fs::path& file, const RawLayout& l, const ReadPolicy& policy) {
  const std::map<std::string, std::pair<int, std::size_t>> types{
      {"int8", {DT_INT8, 1}},     {"uint8", {DT_UINT8, 1}},   {"int16", {DT_INT16, 2}},     {"uint16", {DT_UINT16, 2}},
      {"int32", {DT_INT32, 4}},   {"uint32", {DT_UINT32, 4}}, {"float32", {DT_FLOAT32, 4}}, {"float64", {DT_FLOAT64, 8}}};
  const auto type = types.find(l.type);
  if (type == types.end()) throw IoError(file, "raw type '" + l.type + "' is not one of int8 ... float64");
  for (int a = 0; a < 3; ++a)
    if (l.dims[a] < 2 || l.dims[a] > limits::kMaxAxisSamples) throw IoError(file, "raw dims must each be 2 to 100000");
  for (int a = 0; a < 3; ++a) limits::check_spacing(file, a, l.spacing[a]);
  const std::size_t count = static_cast<std::size_t>(l.dims.x) * l.dims.y * l.dims.z, size = type->second.second;
  std::error_code ec;
  const auto on_disk = fs::file_size(file, ec);
  if (ec) throw IoError(file, fs::exists(file) ? "cannot be read" : "no such file");
  if (on_disk < l.offset || on_disk - l.offset != count * size)
    throw IoError(file, "holds " + std::to_string(on_disk) + " bytes; " + std::to_string(l.dims.x) + "x" + std::to_string(l.dims.y) +
                            "x" + std::to_string(l.dims.z) + " " + l.type + " after " + std::to_string(l.offset) +
                            " header bytes need " + std::to_string(l.offset + count * size));
  // The file's bytes and the floats made of them.
  limits::Budget budget(file, policy);
  budget.take("the volume (" + limits::dims_text({l.dims.x, l.dims.y, l.dims.z}) + " voxels of " + l.type + ")",
              static_cast<double>(on_disk) + static_cast<double>(count) * sizeof(float));
  std::string bytes = read_file_bytes(file, policy);
  auto* data = reinterpret_cast<unsigned char*>(bytes.data() + l.offset);
  if ((std::endian::native == std::endian::big) != l.big_endian && size > 1)
    nifti_swap_Nbytes(static_cast<int64_t>(count), static_cast<int>(size), data);
  std::vector<float> v(count);
  for (std::size_t i = 0; i < count; ++i) {
    v[i] = static_cast<float>(voxel(type->second.first, data + i * size));
    if (!std::isfinite(v[i])) throw IoError(file, "voxel " + std::to_string(i) + " is NaN or infinite");
  }
  glm::dmat4 m(1.0);
  m[0][0] = l.spacing.x, m[1][1] = l.spacing.y, m[2][2] = l.spacing.z;
  m[3] = glm::dvec4(l.origin, 1);
  try {
    return geom::ScalarVolume(l.dims, std::move(v), m, file.stem().string());
  } catch (const std::invalid_argument& e) {
    throw IoError(file, e.what());
  }
}

bool is_volume_file(const fs::path& file) {
  const std::string e = lower_extension(file);
  return is_nifti(file) || e == ".vti" || e == ".nrrd" || e == ".nhdr";
}

geom::ScalarVolume read_volume(const fs::path& file, const std::function<void(const std::string&)>& note,
                               const ReadPolicy& policy) {
  if (is_nifti(file)) return read_nifti(file, note, policy);
  return from_grid(file, policy);
}

}  // namespace cs::io
