// The help overlay (? or F1): every key and mouse action of the viewer.
#pragma once
#include <span>

namespace pv::ui {

struct InputHelp {
  const char* input;
  const char* action;
};

// Every key and mouse action, in the order the overlay lists them.
std::span<const InputHelp> input_help();

// Draws the overlay centred in the window while open; its close button clears
// open.
void help_overlay(bool& open);

}  // namespace pv::ui
