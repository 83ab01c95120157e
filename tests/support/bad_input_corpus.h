#pragma once
// The bad-input corpus of tests/data/make-bad-inputs, written into a folder and read back
// from its manifest: for each file, whether it must fail (error) or render with a warning,
// the text its message must contain, and whether it is given as a model or as a field.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <cs/core/sanitizers.h>

namespace cs::test {

struct BadInput {
  std::filesystem::path file;  // absolute
  std::string kind;            // "error" or "warning"
  std::string text;            // what the message must contain
  bool field = false;          // given as a field (render --field, streamlines), not a model
};

// Under AddressSanitizer the readers' child process has no address-space limit (the
// sanitizer's shadow memory needs terabytes of it), so the files that only that limit stops
// (a 3MF entry that claims 4 GiB, a zip bomb) are read there, or abort in the sanitizer's
// allocator. They are left to the regular build, whose tests CI runs first.
constexpr bool kReadersHaveMemoryLimit = !kAddressSanitizer;
// The cases only the readers' memory limit stops: their message says the limit.
inline bool needs_memory_limit(const std::string& text) { return text.find("can need") != std::string::npos; }
// How many cases of the manifest make_bad_inputs leaves out in this build.
constexpr int kCasesLeftOut = kReadersHaveMemoryLimit ? 0 : 2;

// Writes the corpus into `dir` and returns its cases, in the manifest's order (a gtest
// failure, and no cases, where the script fails), less those this build cannot check
// (kCasesLeftOut).
inline std::vector<BadInput> make_bad_inputs(const std::filesystem::path& dir) {
  const std::string command = "bash " CS_SOURCE_DIR "/tests/data/make-bad-inputs '" + dir.string() + "'";
  if (std::system(command.c_str()) != 0) {
    ADD_FAILURE() << command << " failed";
    return {};
  }
  std::vector<BadInput> cases;
  std::ifstream manifest(dir / "manifest.tsv");
  for (std::string line; std::getline(manifest, line);) {
    std::istringstream fields(line);
    std::string file, kind, text, form;
    std::getline(fields, file, '\t');
    std::getline(fields, kind, '\t');
    std::getline(fields, text, '\t');
    std::getline(fields, form, '\t');
    EXPECT_TRUE(form.empty() || form == "model" || form == "field") << line;
    const std::filesystem::path path(file);
    if (!kReadersHaveMemoryLimit && needs_memory_limit(text)) continue;
    cases.push_back({path.is_absolute() ? path : dir / path, kind, text, form == "field"});
  }
  return cases;
}

// `message` less every occurrence of the file's path, so that a TEXT that happens to be part
// of the path (a file called no-model.3mf, TEXT "model") is not found there.
inline std::string without_path(std::string message, const std::filesystem::path& file) {
  for (const std::string& p : {file.string(), file.filename().string()})
    for (std::size_t at; (at = message.find(p)) != std::string::npos;) message.erase(at, p.size());
  return message;
}

// The modification times of the files in `file`'s folder (links not followed), to see that
// reading it changed none: the file itself, the files it refers to beside it, and the
// members of a numbered series (whose FILE is a pattern, U_##.vti, and no file).
inline std::map<std::filesystem::path, std::filesystem::file_time_type> folder_mtimes(const std::filesystem::path& file) {
  std::map<std::filesystem::path, std::filesystem::file_time_type> times;
  for (const auto& entry : std::filesystem::directory_iterator(file.parent_path()))
    if (entry.is_regular_file() && !entry.is_symlink()) times[entry.path()] = entry.last_write_time();
  return times;
}

}  // namespace cs::test
