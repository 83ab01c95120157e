// The read policy's parts: memory sizes as users write them, the budget check, messages on
// one line, and references kept inside the model's folder.
#include <cs/io/io_error.h>
#include <cs/io/read_policy.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "support/temp_dir.h"

namespace cs::io {
namespace {
namespace fs = std::filesystem;

constexpr double kTiB = 1024.0 * 1024 * 1024 * 1024;

std::string refusal(const std::string& text) {
  try {
    (void)parse_memory_size(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ReadPolicy, MemorySizesInBinaryUnits) {
  EXPECT_EQ(parse_memory_size("4G"), std::size_t{4} << 30);
  EXPECT_EQ(parse_memory_size("4GB"), std::size_t{4} << 30);
  EXPECT_EQ(parse_memory_size("4GiB"), std::size_t{4} << 30);
  EXPECT_EQ(parse_memory_size("512m"), std::size_t{512} << 20);
  EXPECT_EQ(parse_memory_size("1.5G"), std::size_t{3} << 29);
  EXPECT_EQ(parse_memory_size("2048k"), std::size_t{2} << 20);
  EXPECT_EQ(parse_memory_size("1048576"), std::size_t{1} << 20);
  for (const char* bad : {"", "G", "4X", "four", "4 G", "4GG"}) EXPECT_NE(refusal(bad).find("expected a size such as"), std::string::npos) << bad;
}

TEST(ReadPolicy, MemorySizesAcceptTheBoundsTheyState) {
  // The message states the range; both of its ends are accepted, just past them refused.
  EXPECT_EQ(parse_memory_size("1M"), std::size_t{1} << 20);
  EXPECT_EQ(parse_memory_size("1000000T"), static_cast<std::size_t>(1e6 * kTiB));
  for (const char* out : {"1023k", "1000001T", "0", "-4G", "nan", "inf"})
    EXPECT_EQ(refusal(out), "must be between 1M and 1000000T, inclusive, got '" + std::string(out) + "'") << out;
}

TEST(ReadPolicy, SizesAreSaidInTheirLargestUnit) {
  EXPECT_EQ(memory_size_text(17), "17 bytes");
  EXPECT_EQ(memory_size_text(12 * 1024), "12.0 KiB");
  EXPECT_EQ(memory_size_text(std::size_t{3} << 29), "1.5 GiB");
}

TEST(ReadPolicy, TheBudgetRefusesWhatIsOverIt) {
  ReadPolicy policy;
  policy.memory_budget = std::size_t{1} << 20;
  EXPECT_NO_THROW(check_budget("a.vti", "its 1 voxel", 1024.0 * 1024, policy));
  try {
    check_budget("a.vti", "its voxels", 1024.0 * 1024 + 1, policy);
    ADD_FAILURE() << "over the budget, not refused";
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), "a.vti: its voxels needs 1.0 MiB, over the memory budget of 1.0 MiB (--memory-budget)");
  }
  try {  // a size computed from a NaN in a file is refused (and said), not cast
    check_budget("a.vti", "its voxels", std::nan(""), policy);
    ADD_FAILURE() << "NaN bytes, not refused";
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), "a.vti: its voxels needs a size that is not a number, over the memory budget of 1.0 MiB (--memory-budget)");
  }
}

TEST(ReadPolicy, MessagesStayOnOneLine) {
  // A file's text (or name) quoted in a message cannot break the user's one line.
  const IoError e("dir/a\nb.off", "line 'x\r\ny\tz' has \x01 in it");
  EXPECT_STREQ(e.what(), "dir/a b.off: line 'x  y z' has ? in it");
}

TEST(ReadPolicy, MessagesKeepUtf8AndReplaceWhatIsNot) {
  // Well-formed UTF-8 is the user's (a part named in Greek or Japanese) and stays.
  EXPECT_EQ(one_line("B\xc3\xa9zier \xce\xb1 \xe6\xa8\xa1\xe5\x9e\x8b \xf0\x9f\x9a\x97"),
            "B\xc3\xa9zier \xce\xb1 \xe6\xa8\xa1\xe5\x9e\x8b \xf0\x9f\x9a\x97");
  // A C1 control (U+009B, an escape to some terminals) and DEL: '?' each.
  EXPECT_EQ(one_line("a\xc2\x9b" "31mb\x7f"), "a?31mb?");
  // Bytes that are not UTF-8: a stray continuation, a lead byte cut short at the end or
  // before ASCII, an overlong '/' in two and in three bytes, a surrogate, past U+10FFFF, 0xff: '?' a byte.
  EXPECT_EQ(one_line("\x80|\xc3|\xe6\xa8|\xc0\xaf|\xe0\x80\xaf|\xed\xa0\x80|\xf4\x90\x80\x80|\xff|\xe6"),
            "?|?|??|??|???|???|????|?|?");
  const IoError e("m\xff.ply", "vertex \xfe\x01");
  EXPECT_STREQ(e.what(), "m?.ply: vertex ??");
}

TEST(ReadPolicy, ReferencesStayInTheModelsFolder) {
  const fs::path dir = test::temp_dir();
  fs::create_directories(dir / "model");
  fs::create_directories(dir / "outside");
  std::ofstream(dir / "outside" / "x.bin") << "x";
  fs::create_symlink(dir / "outside" / "x.bin", dir / "model" / "link.bin");
  const fs::path model = dir / "model" / "a.gltf";
  const ReadPolicy policy;
  EXPECT_EQ(resolve_reference(model, "data.bin", "buffer", policy), dir / "model" / "data.bin");
  EXPECT_EQ(resolve_reference(model, "sub/../data.bin", "buffer", policy), dir / "model" / "sub/../data.bin");
  for (const std::string& out : {std::string("../outside/x.bin"), (dir / "outside" / "x.bin").string(), std::string("link.bin"),
                                 std::string("/etc/hostname")}) {
    SCOPED_TRACE(out);
    try {
      (void)resolve_reference(model, out, "buffer", policy);
      ADD_FAILURE() << "not refused";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("buffer '" + out + "' is outside the model's folder"), std::string::npos) << e.what();
    }
  }
  ReadPolicy allow;
  allow.allow_external_files = true;
  EXPECT_NO_THROW((void)resolve_reference(model, "../outside/x.bin", "buffer", allow));
  // Folder by folder: /d/model is not inside /d/mod.
  EXPECT_FALSE(inside_folder(dir / "mod", dir / "model" / "a.gltf"));
  EXPECT_TRUE(inside_folder(dir / "model", dir / "model" / "a.gltf"));
}

}  // namespace
}  // namespace cs::io
