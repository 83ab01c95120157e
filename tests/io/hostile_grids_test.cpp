// Hostile grid and volume files, written here: headers that claim far more data than the
// file holds or than the memory budget allows are refused before anything is allocated
// (the NIfTI, NRRD, VTI, legacy VTK and raw readers), spacing that is not positive is named
// by axis, and references (NRRD data files in all three forms, .pvd members, the files of a
// numbered series) stay in the model's folder unless ReadPolicy::allow_external_files.
#include <cs/io/field_file.h>
#include <cs/io/grid_data.h>
#include <cs/io/io_error.h>
#include <cs/io/isolated_read.h>
#include <cs/io/read_policy.h>
#include <cs/io/volume_file.h>
#include <gtest/gtest.h>
#include <nifti2_io.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include "support/temp_dir.h"

namespace cs::io {
namespace {
namespace fs = std::filesystem;

constexpr std::size_t kMiB = std::size_t{1} << 20;
const ReadPolicy kSmallBudget{.memory_budget = kMiB};
const ReadPolicy kExternalAllowed{.allow_external_files = true};

fs::path write(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
  return file;
}

// The message of the IoError `read` throws, or "no error".
std::string error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const IoError& e) {
    return e.what();
  }
  return "no error";
}

std::string grid_error(const fs::path& file, const ReadPolicy& policy = {}) {
  return error_of([&] { (void)read_grid(file, policy); });
}

std::string field_error(const fs::path& file, const ReadPolicy& policy = {}) {
  return error_of([&] { (void)read_vector_field(file, {}, policy); });
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

std::string floats(std::size_t n, float v = 1) {
  std::string s(n * sizeof(float), '\0');
  for (std::size_t i = 0; i < n; ++i) std::memcpy(s.data() + i * sizeof(float), &v, sizeof v);
  return s;
}

// ---- NIfTI

fs::path nifti(const fs::path& file, int nx, int ny, int nz) {
  const int64_t dims[8] = {3, nx, ny, nz, 1, 1, 1, 1};
  nifti_image* n = nifti_make_new_nim(dims, DT_FLOAT32, 1);  // zeros
  static_cast<float*>(n->data)[0] = 1;
  nifti_set_filenames(n, file.c_str(), 0, 1);
  nifti_image_write(n);
  nifti_image_free(n);
  return file;
}

TEST(HostileGrids, NiftiClaimingMoreThanItsFileIsRefusedBeforeAllocating) {
  const fs::path dir = test::temp_dir();
  std::string bytes = read_file_bytes(nifti(dir / "small.nii", 4, 4, 4));
  ASSERT_GE(bytes.size(), 352u);
  // The 352-byte NIfTI-1 header alone, with dim[1..3] (bytes 42, 44, 46) of 4000.
  bytes.resize(352);
  for (const int at : {42, 44, 46}) {
    const std::int16_t d = 4000;
    std::memcpy(bytes.data() + at, &d, 2);
  }
  const std::string e = error_of([&] { (void)read_volume(write(dir / "huge.nii", bytes)); });
  EXPECT_HAS(e, "huge.nii: ends before its data does (truncated?): header claims 4000x4000x4000 voxels of 4 bytes "
                "(238.4 GiB); the file has room for 0 bytes");
}

TEST(HostileGrids, NiftiOverTheBudgetIsRefusedAndFineWithTheDefault) {
  const fs::path dir = test::temp_dir();
  const fs::path file = nifti(dir / "ten.nii", 160, 128, 128);  // 10 MiB of float32
  EXPECT_EQ(read_volume(file).dims(), glm::ivec3(160, 128, 128));
  const std::string e = error_of([&] { (void)read_volume(file, {}, kSmallBudget); });
  EXPECT_HAS(e, "ten.nii: the volume (160x128x128 voxels of 4 bytes) needs 20.0 MiB, over the memory budget of 1.0 MiB");
}

// ---- NRRD

const std::string kNrrdHead = "NRRD0004\ntype: float\ndimension: 3\n";

TEST(HostileGrids, NrrdClaimingMoreThanItsDataIsRefused) {
  const fs::path dir = test::temp_dir();
  write(dir / "d.raw", std::string(10, '\0'));
  const std::string detached = grid_error(write(dir / "huge.nhdr", kNrrdHead + "sizes: 100000 100000 1000\nencoding: raw\n"
                                                                                "endian: little\ndata file: d.raw\n"));
  EXPECT_HAS(detached, "huge.nhdr: header claims 100000x100000x1000 samples of 4 bytes (36.4 TiB); the data file has room "
                       "for 10 bytes");
  const std::string attached = grid_error(
      write(dir / "huge.nrrd", kNrrdHead + "sizes: 100000 100000 1000\nencoding: raw\nendian: little\n\n" + std::string(10, '\0')));
  EXPECT_HAS(attached, "huge.nrrd: header claims 100000x100000x1000 samples of 4 bytes (36.4 TiB); the file has room for 10 bytes");
  const std::string gz = grid_error(
      write(dir / "gz.nrrd", kNrrdHead + "sizes: 100000 100000 1000\nencoding: gzip\nendian: little\n\n" + std::string(10, '\0')));
  EXPECT_HAS(gz, "gz.nrrd: header claims 100000x100000x1000 samples of 4 bytes");
  const std::string ascii = grid_error(write(dir / "ascii.nrrd", kNrrdHead + "sizes: 1000 1000 1000\nencoding: ascii\n\n1 2 3\n"));
  EXPECT_HAS(ascii, "ascii.nrrd: header claims 1000x1000x1000 samples of 4 bytes in ASCII");
  EXPECT_HAS(grid_error(write(dir / "wide.nrrd", kNrrdHead + "sizes: 200000 2 2\nencoding: ascii\n\n1\n")),
             "wide.nrrd: axis 0 has 200000 samples (at most 100000)");
}

TEST(HostileGrids, NrrdOverTheBudgetIsRefusedAndFineWithTheDefault) {
  const fs::path dir = test::temp_dir();
  const fs::path file =
      write(dir / "ten.nrrd", kNrrdHead + "sizes: 160 128 128\nencoding: raw\nendian: little\n\n" + floats(160 * 128 * 128));
  EXPECT_EQ(read_grid(file).dims, glm::ivec3(160, 128, 128));
  EXPECT_HAS(grid_error(file, kSmallBudget),
             "ten.nrrd: the data (160x128x128 samples of float) needs 20.0 MiB, over the memory budget of 1.0 MiB");
}

TEST(HostileGrids, NrrdZeroOrNegativeSpacingIsNamedByAxis) {
  const fs::path dir = test::temp_dir();
  const std::string data = "encoding: ascii\n\n1 2 3 4 5 6 7 8\n";
  EXPECT_HAS(grid_error(write(dir / "neg.nrrd", kNrrdHead + "sizes: 2 2 2\nspacings: 1 1 -2\n" + data)),
             "neg.nrrd: spacing -2 on axis 2: must be positive");
  EXPECT_HAS(grid_error(write(dir / "flat.nrrd", kNrrdHead + "sizes: 2 2 2\nspace dimension: 3\n"
                                                              "space directions: (1,0,0) (0,0,0) (0,0,1)\n" + data)),
             "flat.nrrd: spacing 0 on axis 1: must be positive");
  // Not given at all: 1.
  EXPECT_EQ(read_grid(write(dir / "plain.nrrd", kNrrdHead + "sizes: 2 2 2\n" + data)).spacing, core::Vec3(1));
}

// A folder with a model/ and an outside/ beside it; outside/x.raw holds 8 floats.
struct Folders {
  fs::path model, outside;
  explicit Folders(const fs::path& dir) : model(dir / "model"), outside(dir / "outside") {
    fs::create_directories(model);
    write(outside / "x.raw", floats(8, 2));
    write(model / "ok.raw", floats(8, 3));
  }
};

const std::string kDetached = kNrrdHead + "sizes: 2 2 2\nencoding: raw\nendian: little\n";

TEST(HostileGrids, NrrdDataFilesStayInTheHeadersFolder) {
  const Folders f(test::temp_dir());
  fs::create_symlink(f.outside / "x.raw", f.model / "link.raw");
  const auto outside = [&](const std::string& note) {
    return "is outside the model's folder " + fs::weakly_canonical(f.model).string() + " (" + note +
           "give --allow-external-files to read it)";
  };
  const std::string abs = (f.outside / "x.raw").string();
  struct Case {
    std::string name, field, reference, note = "";
  };
  for (const Case& c : {Case{"etc.nhdr", "data file: /etc/hostname", "data file '/etc/hostname'"},
                        Case{"abs.nhdr", "data file: " + abs, "data file '" + abs + "'"},
                        Case{"up.nhdr", "data file: ../outside/x.raw", "data file '../outside/x.raw'"},
                        Case{"nospace.nhdr", "datafile: ../outside/x.raw", "data file '../outside/x.raw'"},
                        Case{"link.nhdr", "data file: link.raw", "data file 'link.raw'",
                             "it leads to " + fs::weakly_canonical(f.outside / "x.raw").string() + "; "},
                        Case{"list.nhdr", "data file: LIST\nok.raw\n../outside/x.raw", "data file '../outside/x.raw'"},
                        Case{"pattern.nhdr", "data file: ../outside/x%d.raw 1 2 1", "data file pattern '../outside/x%d.raw'"}}) {
    SCOPED_TRACE(c.name);
    const fs::path file = write(f.model / c.name, kDetached + c.field + "\n");
    EXPECT_HAS(grid_error(file), (f.model / c.name).string() + ": " + c.reference + " " + outside(c.note));
  }
  // Refused before teem reads the header: teem stops at the field after it, unread.
  EXPECT_HAS(grid_error(write(f.model / "before.nhdr", kDetached + "data file: ../outside/x.raw\nno such field: 1\n")),
             "before.nhdr: data file '../outside/x.raw' " + outside(""));
  // Allowed: read, from where the header says.
  for (const std::string name : {"abs.nhdr", "up.nhdr", "link.nhdr"}) {
    SCOPED_TRACE(name);
    const GridData g = read_grid(f.model / name, kExternalAllowed);
    ASSERT_EQ(g.arrays.size(), 1u);
    EXPECT_EQ(g.arrays[0].values, std::vector<float>(8, 2));
  }
  // Inside: read without leave.
  EXPECT_EQ(read_grid(write(f.model / "in.nhdr", kDetached + "data file: ok.raw\n")).arrays[0].values, std::vector<float>(8, 3));
}

TEST(HostileGrids, AnNhdrsReaderHasTheTimeOfItsDataFiles) {
  // The reader's time follows the bytes it reads: a small header of large data files gets
  // the data's time, not the header's.
  const Folders f(test::temp_dir());
  write(f.model / "s01.raw", std::string(3 * kMiB, '\0'));
  write(f.model / "s02.raw", std::string(5 * kMiB, '\0'));
  const fs::path header = write(f.model / "p.nhdr", kDetached + "data file: s%02d.raw 1 2 1\n");
  const double bytes = nrrd_bytes_to_read(header);
  EXPECT_DOUBLE_EQ(bytes, static_cast<double>(fs::file_size(header) + 8 * kMiB));
  EXPECT_DOUBLE_EQ(reading_seconds(bytes), 30 + bytes / kMiB);
  EXPECT_DOUBLE_EQ(reading_seconds(1e15), 3600);
  // Attached data: the file itself.
  const fs::path attached = write(f.model / "a.nrrd", kNrrdHead + "sizes: 2 2 2\nencoding: raw\nendian: little\n\n" + floats(8));
  EXPECT_DOUBLE_EQ(nrrd_bytes_to_read(attached), static_cast<double>(fs::file_size(attached)));
  // A data file out of the folder is refused here too.
  EXPECT_THROW((void)nrrd_bytes_to_read(write(f.model / "up.nhdr", kDetached + "data file: ../outside/x.raw\n")), IoError);
}

TEST(HostileGrids, NrrdDataFilePatternsAndListsAreCheckedNameByName) {
  const Folders f(test::temp_dir());
  // Two slices of 2x2, by a pattern and by a list: read, every value where it belongs.
  write(f.model / "s01.raw", floats(4, 5));
  write(f.model / "s02.raw", floats(4, 6));
  std::vector<float> expected(4, 5);
  expected.insert(expected.end(), 4, 6);
  EXPECT_EQ(read_grid(write(f.model / "p.nhdr", kDetached + "data file: s%02d.raw 1 2 1\n")).arrays[0].values, expected);
  EXPECT_EQ(read_grid(write(f.model / "l.nhdr", kDetached + "data file: LIST\ns01.raw\ns02.raw\n")).arrays[0].values, expected);
  // A pattern whose names include a link out of the folder.
  write(f.outside / "s02.raw", floats(4, 7));
  fs::create_symlink(f.outside / "s02.raw", f.model / "t02.raw");
  write(f.model / "t01.raw", floats(4, 5));
  EXPECT_HAS(grid_error(write(f.model / "t.nhdr", kDetached + "data file: t%02d.raw 1 2 1\n")),
             "t.nhdr: data file 't02.raw' is outside the model's folder");
  // A pattern that sprintf would misread, and one naming more files than any grid has.
  EXPECT_HAS(grid_error(write(f.model / "s.nhdr", kDetached + "data file: s%02d%s.raw 1 2 1\n")),
             "s.nhdr: data file pattern 's%02d%s.raw' is not a name with one %d or %0Nd (N at most 20)");
  EXPECT_HAS(grid_error(write(f.model / "many.nhdr", kDetached + "data file: s%d.raw 1 2000000 1\n")),
             "many.nhdr: data file pattern 's%d.raw' names 2000000 files (at most 100000)");
}

// ---- VTK XML ImageData

std::string vti(const std::string& extent, const std::string& array, const std::string& spacing = "1 1 1",
                const std::string& appended = "") {
  return R"(<?xml version="1.0"?>
<VTKFile type="ImageData" version="1.0" byte_order="LittleEndian" header_type="UInt32">
  <ImageData WholeExtent=")" + extent + R"(" Origin="0 0 0" Spacing=")" + spacing + R"(">
    <Piece Extent=")" + extent + R"(">
      <PointData Scalars="p">)" + array + R"(</PointData>
    </Piece>
  </ImageData>
)" + appended + "</VTKFile>\n";
}

TEST(HostileGrids, VtiWholeExtentClaimingMoreThanTheFileIsRefused) {
  const fs::path dir = test::temp_dir();
  const std::string extent = "0 99999 0 99999 0 999";
  const std::string binary = grid_error(write(
      dir / "b.vti", vti(extent, R"(<DataArray type="Float32" Name="p" format="binary">AAAAAAAAAAAA</DataArray>)")));
  EXPECT_HAS(binary,
             "b.vti: array 'p' is shorter than its extent: header claims 100000x100000x1000 points of 1 Float32 in "
             "array 'p' (36.4 TiB); the file has room for 9 bytes");
  // zlib: a compression header claiming blocks that add up to the extent, and no data.
  std::string words;
  for (const std::uint32_t w : {10000u, 1u << 30, 0u}) words.append(reinterpret_cast<const char*>(&w), 4);
  const std::string z = grid_error(write(
      dir / "z.vti", vti(extent, R"(<DataArray type="Float32" Name="p" format="appended" offset="0"/>)", "1 1 1",
                         "<AppendedData encoding=\"raw\">_" + words + "</AppendedData>\n")));
  EXPECT_HAS(z,
             "z.vti: array 'p' is shorter than its extent: header claims 100000x100000x1000 points of 1 Float32 in "
             "array 'p' (36.4 TiB); the file has room for");
  const std::string ascii = grid_error(
      write(dir / "a.vti", vti(extent, R"(<DataArray type="Float32" Name="p" format="ascii">1 2 3</DataArray>)")));
  EXPECT_HAS(ascii,
             "a.vti: array 'p' is shorter than its extent: header claims 100000x100000x1000 points of 1 Float32 in "
             "array 'p'");
}

TEST(HostileGrids, VtiOverTheBudgetIsRefusedAndFineWithTheDefault) {
  const fs::path dir = test::temp_dir();
  const std::string data = floats(160 * 128 * 128);
  std::string header(4, '\0');
  const auto n = static_cast<std::uint32_t>(data.size());
  std::memcpy(header.data(), &n, 4);
  const fs::path file = write(dir / "ten.vti", vti("0 159 0 127 0 127", R"(<DataArray type="Float32" Name="p" format="appended" offset="0"/>)",
                                                   "1 1 1", "<AppendedData encoding=\"raw\">_" + header + data + "</AppendedData>\n"));
  EXPECT_EQ(read_grid(file).dims, glm::ivec3(160, 128, 128));
  EXPECT_HAS(grid_error(file, kSmallBudget), "ten.vti: the whole file needs 10.0 MiB, over the memory budget of 1.0 MiB");
  // A budget the file fits in, but not the file and the array decoded beside it.
  const ReadPolicy fifteen{.memory_budget = 15 * kMiB};
  EXPECT_HAS(grid_error(file, fifteen), "ten.vti: array 'p' (160x128x128 points of 1 Float32) needs");
}

TEST(HostileGrids, VtiZeroOrNegativeSpacingIsNamedByAxis) {
  const fs::path dir = test::temp_dir();
  const std::string array = R"(<DataArray type="Float32" Name="p" format="ascii">1 2 3 4 5 6 7 8</DataArray>)";
  EXPECT_HAS(grid_error(write(dir / "neg.vti", vti("0 1 0 1 0 1", array, "1 -1 1"))), "neg.vti: spacing -1 on axis 1: must be positive");
  EXPECT_HAS(grid_error(write(dir / "zero.vti", vti("0 1 0 1 0 1", array, "1 1 0"))), "zero.vti: spacing 0 on axis 2: must be positive");
}

// ---- legacy VTK STRUCTURED_POINTS

std::string legacy(const std::string& format, const std::string& dims, const std::string& spacing = "1 1 1") {
  return "# vtk DataFile Version 3.0\nhostile\n" + format + "\nDATASET STRUCTURED_POINTS\nDIMENSIONS " + dims +
         "\nORIGIN 0 0 0\nSPACING " + spacing + "\n";
}

TEST(HostileGrids, LegacyVtkDimensionsClaimingMoreThanTheFileAreRefused) {
  const fs::path dir = test::temp_dir();
  const std::string binary = grid_error(write(
      dir / "b.vtk", legacy("BINARY", "1000 1000 1000") + "POINT_DATA 1000000000\nSCALARS p float\nLOOKUP_TABLE default\n" +
                         std::string(10, '\0')));
  EXPECT_HAS(binary, "b.vtk: data shorter than its dimensions promise (truncated?): header claims 1000x1000x1000 points of 1 "
                     "float for SCALARS p (3.7 GiB); the file has room for 10 bytes");
  // ASCII: 2 characters a value at least.
  const std::string ascii = grid_error(write(
      dir / "a.vtk", legacy("ASCII", "1000 1000 1000") + "POINT_DATA 1000000000\nVECTORS U double\n1 2 3\n"));
  EXPECT_HAS(ascii, "a.vtk: data shorter than its dimensions promise (truncated?): header claims 1000x1000x1000 points of 3 "
                    "double in ASCII, 2 characters a value for VECTORS U (5.6 GiB); the file has room for 8 bytes");
}

TEST(HostileGrids, LegacyVtkOverTheBudgetIsRefusedAndFineWithTheDefault) {
  const fs::path dir = test::temp_dir();
  const fs::path file = write(dir / "ten.vtk", legacy("BINARY", "160 128 128") +
                                                   "POINT_DATA 2621440\nSCALARS p float\nLOOKUP_TABLE default\n" +
                                                   floats(160 * 128 * 128));
  EXPECT_EQ(read_grid(file).dims, glm::ivec3(160, 128, 128));
  EXPECT_HAS(grid_error(file, kSmallBudget), "ten.vtk: the whole file needs 10.0 MiB, over the memory budget of 1.0 MiB");
  const ReadPolicy fifteen{.memory_budget = 15 * kMiB};
  EXPECT_HAS(grid_error(file, fifteen), "ten.vtk: SCALARS p (160x128x128 points of 1 float) needs");
}

TEST(HostileGrids, LegacyVtkZeroOrNonFiniteSpacingIsNamedByAxis) {
  const fs::path dir = test::temp_dir();
  const std::string data = "POINT_DATA 8\nSCALARS p float\nLOOKUP_TABLE default\n1 2 3 4 5 6 7 8\n";
  EXPECT_HAS(grid_error(write(dir / "zero.vtk", legacy("ASCII", "2 2 2", "1 1 0") + data)), "zero.vtk: spacing 0 on axis 2: must be positive");
  EXPECT_HAS(grid_error(write(dir / "inf.vtk", legacy("ASCII", "2 2 2", "1 inf 1") + data)), "inf.vtk: spacing inf on axis 1: must be finite");
}

// ---- raw volumes

TEST(HostileGrids, RawVolumesCheckSpacingAndBudget) {
  const fs::path dir = test::temp_dir();
  const fs::path file = write(dir / "r.raw", floats(160 * 128 * 128));
  RawLayout l;
  l.dims = {160, 128, 128};
  l.type = "float32";
  EXPECT_EQ(read_raw_volume(file, l).dims(), glm::ivec3(160, 128, 128));
  EXPECT_HAS(error_of([&] { (void)read_raw_volume(file, l, kSmallBudget); }),
             "r.raw: the volume (160x128x128 voxels of float32) needs 20.0 MiB, over the memory budget of 1.0 MiB");
  l.spacing = {1, 1, 0};
  EXPECT_HAS(error_of([&] { (void)read_raw_volume(file, l); }), "r.raw: spacing 0 on axis 2: must be positive");
  // An offset past the file's end is a size mismatch, not an overflow.
  l.spacing = core::Vec3(1);
  l.offset = ~std::size_t{0} - 10;
  EXPECT_HAS(error_of([&] { (void)read_raw_volume(file, l); }), "r.raw: holds 10485760 bytes;");
}

// ---- series

// A 2x2x2 .vti of constant vectors (1, 0, 0).
std::string vector_vti() {
  return vti("0 1 0 1 0 1",
             R"(<DataArray type="Float32" Name="U" NumberOfComponents="3" format="ascii">)"
             "1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0</DataArray>");
}

TEST(HostileGrids, PvdMembersStayInTheCollectionsFolder) {
  const fs::path dir = test::temp_dir();
  write(dir / "model" / "s0.vti", vector_vti());
  write(dir / "outside" / "s1.vti", vector_vti());
  const auto pvd = [&](const std::string& name, const std::string& member) {
    return write(dir / "model" / name, R"(<VTKFile type="Collection"><Collection>
<DataSet timestep="0" file="s0.vti"/><DataSet timestep="1" file=")" + member + R"("/></Collection></VTKFile>)");
  };
  const std::string abs = (dir / "outside" / "s1.vti").string();
  EXPECT_HAS(field_error(pvd("up.pvd", "../outside/s1.vti")),
             "up.pvd: member '../outside/s1.vti' is outside the model's folder");
  EXPECT_HAS(field_error(pvd("abs.pvd", abs)), "abs.pvd: member '" + abs + "' is outside the model's folder");
  EXPECT_FALSE(read_vector_field(dir / "model" / "up.pvd", {}, kExternalAllowed)->steady());
  EXPECT_FALSE(read_vector_field(dir / "model" / "abs.pvd", {}, kExternalAllowed)->steady());
}

TEST(HostileGrids, ASeriesStepOverWhatTheStepsBeforeItLeftNamesTheWholeBudget) {
  const fs::path dir = test::temp_dir();
  for (const char* step : {"s0.vti", "s1.vti", "s2.vti"}) write(dir / step, vector_vti());
  const fs::path pvd = write(dir / "run.pvd", R"(<VTKFile type="Collection"><Collection>
<DataSet timestep="0" file="s0.vti"/><DataSet timestep="1" file="s1.vti"/><DataSet timestep="2" file="s2.vti"/>
</Collection></VTKFile>)");
  // Reading a step needs at once its file, XML and array (950 bytes); each keeps 200 (its
  // 24 floats, 8 vectors and their masks): the third finds 800 of the 1200 left.
  ReadPolicy policy;
  policy.memory_budget = 1200;
  const std::string error = field_error(pvd, policy);
  EXPECT_HAS(error, "run.pvd: member 's2.vti': ");
  EXPECT_HAS(error, "over the 800 bytes that the 2 step(s) before it left of the memory budget of 1.2 KiB (--memory-budget)");
  policy.memory_budget = 1400;
  EXPECT_FALSE(read_vector_field(pvd, {}, policy)->steady());
}

TEST(HostileGrids, NumberedSeriesRefuseALinkOutOfTheirFolder) {
  const fs::path dir = test::temp_dir();
  write(dir / "model" / "U_00.vti", vector_vti());
  write(dir / "outside" / "U_01.vti", vector_vti());
  fs::create_symlink(dir / "outside" / "U_01.vti", dir / "model" / "U_01.vti");
  EXPECT_HAS(field_error(dir / "model" / "U_##.vti"), "U_##.vti: member 'U_01.vti' is outside the model's folder");
  EXPECT_FALSE(read_vector_field(dir / "model" / "U_##.vti", {}, kExternalAllowed)->steady());
  // A link that stays inside is a member like any other.
  fs::remove(dir / "model" / "U_01.vti");
  write(dir / "model" / "real.vti", vector_vti());
  fs::create_symlink("real.vti", dir / "model" / "U_01.vti");
  EXPECT_FALSE(read_vector_field(dir / "model" / "U_##.vti")->steady());
}

}  // namespace
}  // namespace cs::io
