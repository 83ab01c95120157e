#include "cs/view/directory_listing.h"

#include <algorithm>

#include <cs/io/file_extension.h>
#include <cs/scene/formats.h>

namespace cs::view {
namespace fs = std::filesystem;

bool is_openable(const fs::path& file) {
  return scene::format_of_file_name(file) != nullptr || io::lower_extension(file) == ".json";
}

std::vector<DirectoryEntry> list_directory(const fs::path& dir, bool openable_only) {
  std::vector<DirectoryEntry> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, fs::directory_options::skip_permission_denied)) {
    std::error_code ec;
    const bool directory = e.is_directory(ec);
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;  // hidden
    if (!directory && openable_only && !is_openable(e.path())) continue;
    out.push_back({name, directory});
  }
  std::sort(out.begin(), out.end(), [](const DirectoryEntry& a, const DirectoryEntry& b) {
    return a.directory != b.directory ? a.directory : a.name < b.name;
  });
  return out;
}

}  // namespace cs::view
