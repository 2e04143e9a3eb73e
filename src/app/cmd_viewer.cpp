// phongview viewer (placeholder until its issue lands).
#include "app/commands.hpp"
#include "scene/input_error.hpp"

namespace pv {
int run_viewer(const Args&) { throw InputError("", "", "the viewer command is not available yet"); }
}  // namespace pv
