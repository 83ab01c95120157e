#include "file_browser.h"

#include <imgui.h>

#include <utility>

namespace cs::view {

namespace fs = std::filesystem;

void FileBrowser::open(const std::string& title, const fs::path& dir, bool openable_only) {
  title_ = title;
  openable_only_ = openable_only;
  open_ = popup_ = true;
  std::error_code ec;
  enter(dir.empty() ? fs::current_path(ec) : dir);
}

void FileBrowser::enter(const fs::path& dir) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(dir, ec);
  try {
    entries_ = list_directory(ec ? dir : canonical, openable_only_);
    dir_ = ec ? dir : canonical;
    error_.clear();
  } catch (const fs::filesystem_error& e) {
    error_ = dir.string() + ": " + e.code().message();
  }
  selected_ = -1;
}

std::optional<std::string> FileBrowser::draw() {
  if (!open_) return std::nullopt;
  if (std::exchange(popup_, false)) ImGui::OpenPopup(title_.c_str());
  ImGui::SetNextWindowSize(ImVec2(460, 380), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title_.c_str(), &open_)) {
    open_ = false;
    return std::nullopt;
  }
  std::optional<std::string> chosen;
  ImGui::TextWrapped("%s", dir_.string().c_str());
  if (ImGui::Button("Up")) enter(dir_.parent_path());
  ImGui::SameLine();
  if (ImGui::Checkbox("only files the viewer opens", &openable_only_)) enter(dir_);
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", error_.c_str());
  ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing()), true);
  std::optional<fs::path> into;
  for (int i = 0; i < static_cast<int>(entries_.size()); ++i) {
    const DirectoryEntry& e = entries_[static_cast<std::size_t>(i)];
    const std::string label = e.directory ? e.name + "/" : e.name;
    if (ImGui::Selectable(label.c_str(), selected_ == i, ImGuiSelectableFlags_AllowDoubleClick)) {
      selected_ = i;
      if (ImGui::IsMouseDoubleClicked(0)) {
        if (e.directory) into = dir_ / e.name;
        else chosen = (dir_ / e.name).string();
      }
    }
  }
  ImGui::EndChild();
  if (into) enter(*into);
  const bool file_selected = selected_ >= 0 && selected_ < static_cast<int>(entries_.size()) &&
                             !entries_[static_cast<std::size_t>(selected_)].directory;
  if (ImGui::Button("Open") && file_selected) chosen = (dir_ / entries_[static_cast<std::size_t>(selected_)].name).string();
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) open_ = false;
  if (chosen) open_ = false;
  if (!open_) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return chosen;
}

}  // namespace cs::view
