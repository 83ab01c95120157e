#pragma once
// A file dialog drawn with Dear ImGui: one directory's folders and the files the viewer
// opens (or all files), up and into folders by click, a file chosen by double click or Open.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <cs/view/directory_listing.h>

namespace cs::view {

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
