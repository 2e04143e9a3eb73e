// What the viewer's panels edit besides the scene: term switches, views,
// file and save requests, the frame-time history. No GL, no ImGui here.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "scene/material.hpp"
#include "scene/scene.hpp"

namespace pv {

enum class SoloTerm { All = 0, Ambient = 1, Diffuse = 2, Specular = 3 };  // "show one term"

struct UiState {
  PhongTerms terms{};  // I_a, I_d, I_s switches and the ungated-specular toggle
  SoloTerm solo = SoloTerm::All;
  ViewMode view = ViewMode::Lit;
  int view_light = 0;  // the light the false-colour views and the probe arrows use
  int object = 0;      // selected in the material panel

  bool show_ui = true;
  bool show_help = false;               // the help overlay (? or F1)
  bool open_focus_request = false;      // Ctrl+O: open the File panel, keyboard in its path field
  bool scene_changed = false;           // a parameter changed this frame: redraw
  bool geometry_changed = false;        // meshes changed (re-orient, open): upload again
  std::string normals_message;          // what the last re-orientation did
  bool show_construction = false;       // draw BA, BC and the right-hand rule on the inspected face
  std::vector<std::string> face_lines;  // what the face inspector shows this frame
  // Sweep export: the --vary of the material parameter under the mouse ("" for
  // none), the one asked for (key S) and where the sheet goes.
  std::string sweep_hover, sweep_request;
  std::string sweep_path = "phongview_sweep.png";

  std::string open_path;            // the path field of the open panel
  std::string browse_folder;        // the file browser's folder ("" : the working directory)
  std::vector<std::string> recent;  // most recent first
  std::string open_request;         // set by the panel; the viewer loads it
  std::string error;                // shown in the UI; the current scene stays

  std::string screenshot_path = "phongview_screenshot.png";
  std::string scene_path = "phongview_scene.json";
  bool screenshot_request = false, screenshot_with_ui = true, save_scene_request = false;
  std::string save_message;

  bool camera_reset_request = false, camera_frame_request = false;
  bool reference_request = false;  // compare the view with the reference renderer (on request only)
  std::string reference_report;    // its result

  std::array<float, 120> frame_ms{};  // ring buffer for the stats plot
  int frame_ms_next = 0;
  void push_frame_ms(float ms) {
    frame_ms[static_cast<std::size_t>(frame_ms_next)] = ms;
    frame_ms_next = (frame_ms_next + 1) % static_cast<int>(frame_ms.size());
  }
};

// The terms the renderer evaluates: the switches, narrowed to one term when soloed.
PhongTerms effective_terms(const UiState& ui);

// Remembers a file in the recent list (most recent first, at most 8, no repeats).
void remember_recent(UiState& ui, const std::string& path);

}  // namespace pv
