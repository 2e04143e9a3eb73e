// The File panel's browser: list a folder, enter folders, open supported files.
#include "ui/file_browser.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include <imgui.h>

namespace pv::ui {

bool openable_file(const std::string& name) {
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".json" || ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".off";
}

std::vector<BrowserEntry> list_folder(const std::string& folder, std::string& error) {
  namespace fs = std::filesystem;
  error.clear();
  std::vector<BrowserEntry> folders, files;
  std::error_code ec;
  const fs::path dir = fs::absolute(folder.empty() ? fs::path(".") : fs::path(folder), ec).lexically_normal();
  if (dir.has_relative_path()) folders.push_back({"..", true});
  fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    error = dir.string() + ": " + ec.message();
    return folders;
  }
  constexpr std::size_t kMaxEntries = 4096;  // a huge folder stays listable
  for (; it != fs::directory_iterator() && folders.size() + files.size() < kMaxEntries; it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code type_ec;
    if (it->is_directory(type_ec)) folders.push_back({name, true});
    else if (openable_file(name)) files.push_back({name, false});
  }
  const auto by_name = [](const BrowserEntry& a, const BrowserEntry& b) { return a.name < b.name; };
  std::sort(folders.begin() + (folders.empty() || folders[0].name != ".." ? 0 : 1), folders.end(), by_name);
  std::sort(files.begin(), files.end(), by_name);
  folders.insert(folders.end(), files.begin(), files.end());
  return folders;
}

void file_browser(UiState& ui) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (ui.browse_folder.empty()) ui.browse_folder = fs::current_path(ec).string();
  ImGui::TextWrapped("folder: %s", ui.browse_folder.c_str());
  std::string error;
  const std::vector<BrowserEntry> entries = list_folder(ui.browse_folder, error);
  if (!error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", error.c_str());
  if (ImGui::BeginListBox("##files", ImVec2(-1.0f, 8.5f * ImGui::GetTextLineHeightWithSpacing()))) {
    for (const BrowserEntry& e : entries) {
      const std::string label = e.folder ? e.name + "/" : e.name;
      if (!ImGui::Selectable(label.c_str(), false)) continue;
      const fs::path p = fs::path(ui.browse_folder) / e.name;
      if (e.folder) ui.browse_folder = p.lexically_normal().string();
      else ui.open_request = ui.open_path = p.string();
    }
    ImGui::EndListBox();
  }
  ImGui::TextDisabled("folders, then .json .obj .ply .stl .off files");
}

}  // namespace pv::ui
