// A small file browser for the File panel: one folder's subfolders and the
// files phongview opens (.json scenes, .obj .ply .stl .off meshes).
#pragma once
#include <string>
#include <vector>

#include "ui/ui_state.hpp"

namespace pv::ui {

struct BrowserEntry {
  std::string name;  // file or folder name, ".." for the parent
  bool folder = false;
};

// The entries of folder: ".." (unless it is the root), its folders, then the
// files with a supported extension (any case), each group sorted by name.
// Hidden entries (a leading '.') are left out; an unreadable folder gives
// only "..", and error says why.
std::vector<BrowserEntry> list_folder(const std::string& folder, std::string& error);

// Whether phongview opens a file of this name (by its extension, any case).
bool openable_file(const std::string& name);

// The browser inside the File panel: clicking a folder enters it, clicking a
// file sets ui.open_request to it.
void file_browser(UiState& ui);

}  // namespace pv::ui
