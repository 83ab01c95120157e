// The format registry: a file is read by what it is; an extension that lies, an empty file
// and an unknown extension are refused naming the file and both formats.
#include <gtest/gtest.h>

#include <fstream>

#include <cs/io/io_error.h>
#include <cs/scene/formats.h>

#include "support/temp_dir.h"

namespace cs::scene {
namespace {
namespace fs = std::filesystem;

fs::path write(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
  return file;
}

std::string refusal(const fs::path& file) {
  try {
    (void)identify(file);
  } catch (const io::IoError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Formats, EveryExtensionHasOneFormat) {
  for (const Format& f : formats())
    for (const std::string& e : f.extensions) EXPECT_EQ(format_of_extension(e), &f) << e;
}

TEST(Formats, ReadsByContentWhereTheFormatHasMagic) {
  const fs::path dir = test::temp_dir();
  EXPECT_EQ(identify(write(dir / "a.step", "ISO-10303-21;\nHEADER;\n")).name, "STEP");
  EXPECT_EQ(identify(write(dir / "a.PLY", "ply\nformat ascii 1.0\n")).name, "PLY");
  EXPECT_EQ(identify(write(dir / "a.vtk", "# vtk DataFile Version 3.0\n")).name, "legacy VTK");
  EXPECT_EQ(identify(write(dir / "a.nrrd", "NRRD0004\n")).name, "NRRD");
  EXPECT_EQ(identify(write(dir / "a.vtp", "\xef\xbb\xbf  <?xml version=\"1.0\"?>")).name, "VTK PolyData");
  EXPECT_EQ(identify(write(dir / "a.obj", "v 0 0 0\n")).name, "OBJ");  // no magic: the extension decides
  EXPECT_EQ(identify(write(dir / "a.nii.gz", "\x1f\x8b\x08")).name, "gzipped NIfTI");
  // NIfTI-1's magic at byte 344, NIfTI-2's at byte 4.
  std::string nifti1(352, '\0'), nifti2(540, '\0');
  nifti1.replace(344, 4, std::string("n+1\0", 4));
  nifti2.replace(4, 4, std::string("n+2\0", 4));
  EXPECT_EQ(identify(write(dir / "one.nii", nifti1)).name, "NIfTI");
  EXPECT_EQ(identify(write(dir / "two.nii", nifti2)).name, "NIfTI");
  EXPECT_NE(refusal(write(dir / "none.nii", std::string(400, 'x'))).find("not a NIfTI file"), std::string::npos);
  EXPECT_EQ(identify("/usr/share/opencascade/data/occ/bottle.brep").name, "BREP");
}

TEST(Formats, AnExtensionThatLiesIsRefusedWithBothNames) {
  const fs::path dir = test::temp_dir();
  const std::string step_as_brep = refusal(write(dir / "part.brep", "ISO-10303-21;\n"));
  EXPECT_NE(step_as_brep.find("part.brep: not a BREP file: its content is STEP (rename it .step)"), std::string::npos)
      << step_as_brep;
  const std::string ply_as_stl = refusal(write(dir / "mesh.stl", "ply\nformat binary_little_endian 1.0\n"));
  EXPECT_NE(ply_as_stl.find("mesh.stl: not a STL file: its content is PLY"), std::string::npos) << ply_as_stl;
  const std::string png_as_stl = refusal(write(dir / "p.stl", "\x89PNG\r\n\x1a\n"));
  EXPECT_NE(png_as_stl.find("p.stl: not a STL file: it is a PNG image"), std::string::npos) << png_as_stl;
  const std::string obj_as_step = refusal(write(dir / "o.step", "v 0 0 0\n"));
  EXPECT_NE(obj_as_step.find("o.step: not a STEP file (it does not begin with 'ISO-10303-21;')"), std::string::npos)
      << obj_as_step;
  const std::string zip_as_obj = refusal(write(dir / "z.obj", "PK\x03\x04rest"));
  EXPECT_NE(zip_as_obj.find("it is a zip archive"), std::string::npos) << zip_as_obj;
}

TEST(Formats, MissingEmptyAndUnknownFilesAreNamed) {
  const fs::path dir = test::temp_dir();
  EXPECT_NE(refusal(dir / "none.obj").find("none.obj: no such file"), std::string::npos);
  EXPECT_NE(refusal(write(dir / "e.stl", "")).find("e.stl: is empty"), std::string::npos);
  EXPECT_NE(refusal(dir).find("is a directory"), std::string::npos);
  const std::string unknown = refusal(write(dir / "notes.txt", "hello"));
  EXPECT_NE(unknown.find("notes.txt: '.txt' is not a format cycleshade reads (it reads .ply"), std::string::npos)
      << unknown;
}

}  // namespace
}  // namespace cs::scene
