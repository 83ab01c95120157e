#pragma once
// What the viewer's file dialog lists: a folder's subfolders and the files the viewer
// opens (those of the format registry, and JSON presets and cameras).
#include <filesystem>
#include <string>
#include <vector>

namespace cs::view {

struct DirectoryEntry {
  std::string name;
  bool directory = false;
};

// The folders (first) and files of `dir`, sorted by name, hidden ones left out; with
// `openable_only`, only the files is_openable takes. Throws std::filesystem::filesystem_error.
[[nodiscard]] std::vector<DirectoryEntry> list_directory(const std::filesystem::path& dir, bool openable_only);
// True for the extensions of scene::formats() (models, CAD parts, volumes, fields) and .json.
[[nodiscard]] bool is_openable(const std::filesystem::path& file);

}  // namespace cs::view
