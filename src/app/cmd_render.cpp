// phongview render (placeholder).
#include "app/commands.hpp"
#include "scene/input_error.hpp"
namespace pv {
int run_render(const Args&) { throw InputError("", "", "not yet"); }
int run_probe(const Args&) { throw InputError("", "", "not yet"); }
}  // namespace pv
