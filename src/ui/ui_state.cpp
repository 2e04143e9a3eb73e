// UiState helpers: the effective term set and the recent-files list.
#include "ui/ui_state.hpp"

#include <algorithm>

namespace pv {

PhongTerms effective_terms(const UiState& ui) {
  PhongTerms t = ui.terms;
  if (ui.solo != SoloTerm::All) {
    t.ambient = ui.solo == SoloTerm::Ambient;
    t.diffuse = ui.solo == SoloTerm::Diffuse;
    t.specular = ui.solo == SoloTerm::Specular;
  }
  return t;
}

void remember_recent(UiState& ui, const std::string& path) {
  if (path.empty()) return;
  std::erase(ui.recent, path);
  ui.recent.insert(ui.recent.begin(), path);
  if (ui.recent.size() > 8) ui.recent.resize(8);
}

}  // namespace pv
