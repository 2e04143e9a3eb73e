// phongview normals (placeholder until its issue lands).
#include "app/commands.hpp"
#include "scene/input_error.hpp"

namespace pv {
int run_normals(const Args&) { throw InputError("", "", "the normals command is not available yet"); }
}  // namespace pv
