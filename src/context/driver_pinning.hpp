// Sanitizer builds: keep Mesa's driver libraries loaded until exit.
#pragma once

namespace pv {

// With AddressSanitizer, glvnd unloads Mesa's EGL/GLX vendor and DRI driver
// at exit, before LeakSanitizer reports, so allocations the driver keeps until
// exit show as "<unknown module>" and escape the driver-only suppressions
// (scripts/lsan-mesa.supp). Pinning the loaded driver libraries keeps their
// names in the report. Does nothing in other builds.
void pin_driver_libraries();

}  // namespace pv
