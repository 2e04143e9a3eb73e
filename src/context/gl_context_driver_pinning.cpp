// Sanitizer builds: keep Mesa's driver libraries loaded until exit.
#include "context/driver_pinning.hpp"

#if PV_ADDRESS_SANITIZER
#include <dlfcn.h>
#include <link.h>

#include <cstring>
#endif

namespace pv {

void pin_driver_libraries() {
#if PV_ADDRESS_SANITIZER
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        const char* name = info->dlpi_name;
        if (name &&
            (std::strstr(name, "EGL_mesa") || std::strstr(name, "GLX_mesa") || std::strstr(name, "_dri.so") ||
             std::strstr(name, "gallium") || std::strstr(name, "glapi")))
          dlopen(name, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
#endif
}

}  // namespace pv
