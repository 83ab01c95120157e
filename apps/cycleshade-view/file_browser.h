#pragma once
// A file dialog drawn with Dear ImGui: one directory's folders and the files the viewer
// opens (or all files), up and into folders by click, a file chosen by double click or Open.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cs::view {

struct DirectoryEntry {
  std::string name;
  bool directory = false;
};

// The folders (first) and files of `dir`, sorted by name; with `openable_only`, only the
// files whose extension the viewer reads. Throws std::filesystem::filesystem_error.
[[nodiscard]] std::vector<DirectoryEntry> list_directory(const std::filesystem::path& dir, bool openable_only);
// True for the extensions cycleshade-view opens (meshes, CAD parts, volumes, fields).
[[nodiscard]] bool is_openable(const std::filesystem::path& file);

class FileBrowser {
 public:
  // Shows the dialog at `dir` (the current directory if empty). `title` names what is
  // chosen ("Open model", "Load preset", ...).
  void open(const std::string& title, const std::filesystem::path& dir, bool openable_only);
  // Draws the dialog while it is open; the file chosen this frame, if any.
  [[nodiscard]] std::optional<std::string> draw();
  [[nodiscard]] bool is_open() const { return open_; }
  void close() { open_ = false; }

 private:
  void enter(const std::filesystem::path& dir);
  std::string title_;
  std::filesystem::path dir_;
  std::vector<DirectoryEntry> entries_;
  std::string error_;
  int selected_ = -1;
  bool open_ = false, popup_ = false, openable_only_ = true;
};

}  // namespace cs::view
