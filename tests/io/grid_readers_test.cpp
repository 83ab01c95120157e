// The grid readers (VTK XML ImageData in every encoding, legacy RECTILINEAR_GRID, NRRD) and
// time series (.pvd, numbered files), on files written here with zlib and base64 done
// independently of the readers, and on the motorbike case when ../shared/data has it.
#include <cs/flow/time_series.h>
#include <cs/io/field_file.h>
#include <cs/io/io_error.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "support/temp_dir.h"
#include "support/require.h"

namespace cs::io {
namespace {
namespace fs = std::filesystem;

// The test field: v(x, y, z) = (y + z, 2 - x, x * 0.5) + t * (1, 0, 0), linear, so
// trilinear interpolation reproduces it exactly on any grid.
flow::Vec3 linear(const flow::Vec3& p, double t = 0) { return {p.y + p.z + t, 2 - p.x, 0.5 * p.x}; }

constexpr int kNx = 4, kNy = 3, kNz = 2;
const flow::Vec3 kOrigin{1, -1, 0.5}, kSpacing{0.5, 1, 2};

std::vector<float> samples(double t = 0) {
  std::vector<float> v;
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) {
        const flow::Vec3 u = linear(kOrigin + flow::Vec3(i, j, k) * kSpacing, t);
        for (int c = 0; c < 3; ++c) v.push_back(static_cast<float>(u[c]));
      }
  return v;
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t b = 0;
    for (std::size_t k = 0; k < 3; ++k) b = (b << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? table[(b >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

template <class T>
std::string bytes_of(T v, bool big_endian) {
  std::string s(sizeof v, '\0');
  std::memcpy(s.data(), &v, sizeof v);
  if (big_endian) std::reverse(s.begin(), s.end());
  return s;
}

struct Encoding {
  std::string format;  // ascii | binary | appended-raw | appended-base64
  bool zlib = false, header64 = false, big_endian = false;
};

// A .vti of samples(t) as VTK would write it in `e` (compressed blocks of 40 bytes, so
// there are several).
std::string vti(const Encoding& e, double t = 0) {
  const std::vector<float> v = samples(t);
  std::string data;
  for (float x : v) data += bytes_of(x, e.big_endian);
  const auto word = [&](std::uint64_t x) {
    return e.header64 ? bytes_of<std::uint64_t>(x, e.big_endian) : bytes_of<std::uint32_t>(static_cast<std::uint32_t>(x), e.big_endian);
  };
  std::string header, body;
  if (!e.zlib) {
    header = word(data.size());
    body = data;
  } else {
    const std::size_t block = 40, blocks = (data.size() + block - 1) / block;
    std::string sizes;
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::string plain = data.substr(b * block, block);
      uLongf n = compressBound(static_cast<uLong>(plain.size()));
      std::string packed(n, '\0');
      compress(reinterpret_cast<Bytef*>(packed.data()), &n, reinterpret_cast<const Bytef*>(plain.data()), static_cast<uLong>(plain.size()));
      packed.resize(n);
      sizes += word(n);
      body += packed;
    }
    header = word(blocks) + word(block) + word(data.size() % block) + sizes;
  }
  std::string x = R"(<?xml version="1.0"?>
<VTKFile type="ImageData" version="1.0" byte_order=")" + std::string(e.big_endian ? "BigEndian" : "LittleEndian") +
                  "\" header_type=\"" + (e.header64 ? "UInt64" : "UInt32") + "\"" +
                  (e.zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") + R"(>
  <ImageData WholeExtent="2 5 0 2 1 2" Origin="0 -1 -1.5" Spacing="0.5 1 2">
    <Piece Extent="2 5 0 2 1 2">
      <PointData Vectors="U">
        <DataArray type="Float32" Name="U" NumberOfComponents="3" format=")";
  const std::string format = e.format.rfind("appended", 0) == 0 ? "appended\" offset=\"0" : e.format;
  x += format + "\">";
  if (e.format == "ascii")
    for (float f : v) x += std::to_string(f) + " ";
  // Uncompressed: one base64 stream of header and data; compressed: header, then data.
  if (e.format == "binary") x += e.zlib ? base64(header) + base64(body) : base64(header + body);
  x += "</DataArray>\n      </PointData>\n    </Piece>\n  </ImageData>\n";
  if (e.format == "appended-raw") x += "  <AppendedData encoding=\"raw\">\n   _" + header + body + "\n  </AppendedData>\n";
  if (e.format == "appended-base64")
    x += "  <AppendedData encoding=\"base64\">\n   _" + (e.zlib ? base64(header) + base64(body) : base64(header + body)) +
         "\n  </AppendedData>\n";
  return x + "</VTKFile>\n";
}

fs::path write(const fs::path& dir, const std::string& name, const std::string& bytes) {
  std::ofstream(dir / name, std::ios::binary) << bytes;
  return dir / name;
}

void expect_the_linear_field(const flow::VectorField& f, const std::string& what, double t = 0) {
  SCOPED_TRACE(what);
  const geom::Bounds d = f.domain();
  EXPECT_LT(glm::length(d.lo - kOrigin), 1e-9);
  EXPECT_LT(glm::length(d.hi - (kOrigin + flow::Vec3(kNx - 1, kNy - 1, kNz - 1) * kSpacing)), 1e-9);
  for (const flow::Vec3 p : {flow::Vec3{1.2, -0.3, 0.9}, flow::Vec3{2.4, 0.9, 2.4}, flow::Vec3{1.0, -1.0, 0.5}}) {
    const auto v = f.at(p, t);
    ASSERT_TRUE(v) << p.x;
    EXPECT_LT(glm::length(*v - linear(p, t)), 1e-5) << p.x << " " << p.y << " " << p.z;
  }
  EXPECT_FALSE(f.at({0.9, 0, 1}, t));  // outside
}

std::string error_of(const fs::path& file) {
  try {
    (void)read_vector_field(file);
  } catch (const IoError& e) {
    return e.what();
  }
  return "no error";
}

TEST(GridReaders, VtiInEveryEncodingGivesTheSameField) {
  const fs::path dir = test::temp_dir();
  int n = 0;
  for (const std::string format : {"ascii", "binary", "appended-raw", "appended-base64"})
    for (bool zlib : {false, true})
      for (bool header64 : {false, true})
        for (bool big : {false, true}) {
          if (format == "ascii" && (zlib || header64 || big)) continue;
          const Encoding e{format, zlib, header64, big};
          const std::string name = format + (zlib ? "-z" : "") + (header64 ? "-64" : "") + (big ? "-be" : "") + ".vti";
          expect_the_linear_field(*read_vector_field(write(dir, name, vti(e))), name);
          ++n;
        }
  EXPECT_EQ(n, 25);
}

TEST(GridReaders, BrokenVtiFilesAreNamed) {
  const fs::path dir = test::temp_dir();
  const std::string raw = vti({"appended-raw", true, true, false});
  const std::string cut = raw.substr(0, raw.find("   _") + 60);
  EXPECT_NE(error_of(write(dir, "cut.vti", cut)).find("cut.vti"), std::string::npos);
  EXPECT_NE(error_of(write(dir, "cut.vti", cut)).find("truncated"), std::string::npos);
  std::string ascii = vti({"ascii"});
  const auto end = ascii.find("</DataArray>");
  ascii.erase(ascii.rfind(' ', end - 2), end - ascii.rfind(' ', end - 2));  // one value fewer
  EXPECT_NE(error_of(write(dir, "short.vti", ascii)).find("shorter than its extent"), std::string::npos);
  std::string uncompressed = vti({"appended-raw"});
  uncompressed.replace(uncompressed.find("   _") + 4, 1, std::string(1, '\x50'));  // byte count 80, not 288
  EXPECT_NE(error_of(write(dir, "count.vti", uncompressed)).find("where its extent needs 288"), std::string::npos);
  std::string zlib = vti({"appended-raw", true});
  zlib[zlib.find("   _") + 4 + 4 * 3 + 4 * 8 + 3] ^= 0x55;  // a byte inside the first compressed block
  EXPECT_NE(error_of(write(dir, "zlib.vti", zlib)).find("zlib"), std::string::npos);
  EXPECT_NE(error_of(write(dir, "poly.vti", "<VTKFile type=\"PolyData\"></VTKFile>")).find("not ImageData"), std::string::npos);
  EXPECT_NE(error_of(write(dir, "lz4.vti", "<VTKFile type=\"ImageData\" compressor=\"vtkLZ4DataCompressor\"></VTKFile>"))
                .find("vtkLZ4DataCompressor"),
            std::string::npos);
  EXPECT_NE(error_of(write(dir, "junk.vti", "<VTKFile type=")).find("not valid XML"), std::string::npos);
  std::string nan = vti({"ascii"});
  nan.replace(nan.find("\">", nan.find("format=\"ascii")) + 2, 1, "nan ");
  EXPECT_NE(error_of(write(dir, "nan.vti", nan)).find("not finite"), std::string::npos);
}

TEST(GridReaders, LegacyRectilinearGridInterpolatesOnItsAxes) {
  const fs::path dir = test::temp_dir();
  // Uneven axes; a linear field is still reproduced exactly.
  const std::vector<double> xs{0, 0.1, 0.5, 2}, ys{-1, 1}, zs{0, 0.2, 3};
  std::string s = "# vtk DataFile Version 3.0\nrect\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 4 2 3\n";
  const auto axis = [&](const char* name, const std::vector<double>& a) {
    s += std::string(name) + "_COORDINATES " + std::to_string(a.size()) + " double\n";
    for (double x : a) s += std::to_string(x) + " ";
    s += "\n";
  };
  axis("X", xs);
  axis("Y", ys);
  axis("Z", zs);
  s += "POINT_DATA 24\nVECTORS U double\n";
  for (double z : zs)
    for (double y : ys)
      for (double x : xs) {
        const flow::Vec3 u = linear({x, y, z});
        s += std::to_string(u.x) + " " + std::to_string(u.y) + " " + std::to_string(u.z) + "\n";
      }
  const auto f = read_vector_field(write(dir, "rect.vtk", s));
  for (const flow::Vec3 p : {flow::Vec3{0.05, 0, 0.1}, flow::Vec3{1.9, 0.7, 2.9}, flow::Vec3{0.3, -0.2, 1.0}}) {
    const auto v = f->at(p, 0);
    ASSERT_TRUE(v);
    EXPECT_LT(glm::length(*v - linear(p)), 1e-6);
  }
  std::string bad = s;
  bad.replace(bad.find("0.500000"), 8, "0.050000");  // x no longer increasing
  EXPECT_NE(error_of(write(dir, "bad.vtk", bad)).find("do not increase"), std::string::npos);
}

TEST(GridReaders, NrrdAttachedAndDetachedGzip) {
  const fs::path dir = test::temp_dir();
  const std::vector<float> v = samples();
  const std::string header = "NRRD0004\ntype: float\ndimension: 4\nsizes: 3 4 3 2\nkinds: 3-vector domain domain domain\n"
                             "space dimension: 3\nspace directions: none (0.5,0,0) (0,1,0) (0,0,2)\n"
                             "space origin: (1,-1,0.5)\n";
  std::string ascii = header + "encoding: ascii\n\n";
  for (float x : v) ascii += std::to_string(x) + "\n";
  expect_the_linear_field(*read_vector_field(write(dir, "a.nrrd", ascii)), "a.nrrd");
  // A detached header with gzip data, little-endian, as written by gzip itself.
  gzFile gz = gzopen((dir / "u.raw.gz").c_str(), "wb");
  gzwrite(gz, v.data(), static_cast<unsigned>(v.size() * sizeof(float)));
  gzclose(gz);
  expect_the_linear_field(*read_vector_field(write(dir, "d.nhdr", header + "encoding: gzip\nendian: little\ndata file: u.raw.gz\n")),
                          "d.nhdr");
  EXPECT_NE(error_of(write(dir, "m.nhdr", header + "encoding: raw\nendian: little\ndata file: missing.raw\n")).find("m.nhdr"), std::string::npos);
  EXPECT_NE(error_of(write(dir, "short.nrrd", header + "encoding: raw\nendian: little\n\n" + std::string(50, '\0'))).find("short.nrrd"),
            std::string::npos);
  EXPECT_NE(error_of(write(dir, "scalar.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: ascii\n\n1 2 3 4 5 6 7 8\n"))
                .find("no vector array"),
            std::string::npos);
}

TEST(GridReaders, TimeSeriesAreLinearInTime) {
  const fs::path dir = test::temp_dir();
  write(dir, "s0.vti", vti({"binary", true}, 0.0));
  write(dir, "s1.vti", vti({"appended-raw"}, 2.0));
  const auto pvd = read_vector_field(write(dir, "u.pvd", R"(<?xml version="1.0"?>
<VTKFile type="Collection" version="0.1"><Collection>
<DataSet timestep="2" part="0" file="s1.vti"/><DataSet timestep="0" part="0" file="s0.vti"/>
</Collection></VTKFile>)"));
  EXPECT_FALSE(pvd->steady());
  ASSERT_TRUE(pvd->time_range());
  EXPECT_EQ(pvd->time_range()->first, 0);
  EXPECT_EQ(pvd->time_range()->second, 2);
  for (double t : {0.0, 0.5, 1.3, 2.0}) expect_the_linear_field(*pvd, "u.pvd at " + std::to_string(t), t);
  // Numbered files: step n at n * time_step.
  write(dir, "U_00.vti", vti({"ascii"}, 0.0));
  write(dir, "U_04.vti", vti({"ascii"}, 2.0));
  const auto numbered = read_vector_field(dir / "U_##.vti", {0.5});
  for (double t : {0.0, 1.0, 2.0}) expect_the_linear_field(*numbered, "U_##.vti at " + std::to_string(t), t);
  // One step is not an unsteady field.
  const std::string one = error_of(write(dir, "one.pvd", R"(<VTKFile type="Collection"><Collection>
<DataSet timestep="0" file="s0.vti"/></Collection></VTKFile>)"));
  EXPECT_NE(one.find("one.pvd"), std::string::npos);
  EXPECT_NE(one.find("1 step(s)"), std::string::npos);
  EXPECT_NE(error_of(dir / "V_##.vti").find("no file matches"), std::string::npos);
  const std::string missing = error_of(write(dir, "gap.pvd", R"(<VTKFile type="Collection"><Collection>
<DataSet timestep="0" file="s0.vti"/><DataSet timestep="1" file="nothere.vti"/></Collection></VTKFile>)"));
  EXPECT_NE(missing.find("gap.pvd: member 'nothere.vti': no such file"), std::string::npos);
}

TEST(GridReaders, TheMotorbikeVtiMatchesItsLegacyTwinAndReadme) {
  const fs::path base = fs::path(CS_SOURCE_DIR) / "../shared/data/motorbike";
  if (!fs::exists(base / "U_near_128x51x51.vti")) CS_SKIP_OR_FAIL_IN_CI(base << " is not here");
  const GridData xml = read_vti(base / "U_near_128x51x51.vti");
  const GridData legacy = read_vtk_legacy_grid(base / "U_near_128x51x51.vtk");
  EXPECT_EQ(xml.dims, glm::ivec3(128, 51, 51));
  ASSERT_TRUE(xml.vectors() && legacy.vectors() && xml.mask());
  EXPECT_EQ(xml.vectors()->values, legacy.vectors()->values);  // both written by VTK from one grid
  std::size_t masked = 0;
  for (float m : xml.mask()->values) masked += m == 0;
  EXPECT_EQ(masked, 9890u);  // the README's count
  EXPECT_LT(glm::length(xml.origin - flow::Vec3(-0.6, -0.8, 0)), 1e-6);
}

}  // namespace
}  // namespace cs::io
