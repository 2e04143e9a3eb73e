// phongview bench (placeholder until its issue lands).
#include "app/commands.hpp"
#include "scene/input_error.hpp"

namespace pv {
int run_bench(const Args&) { throw InputError("", "", "the bench command is not available yet"); }
}  // namespace pv
