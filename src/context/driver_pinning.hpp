// Sanitizer builds: keep Mesa's driver libraries loaded until exit.
#pragma once

// 1 in AddressSanitizer builds, GCC's (__SANITIZE_ADDRESS__) or clang's.
#if defined(__SANITIZE_ADDRESS__)
#define PV_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PV_ADDRESS_SANITIZER 1
#endif
#endif
#ifndef PV_ADDRESS_SANITIZER
#define PV_ADDRESS_SANITIZER 0
#endif

namespace pv {

// With AddressSanitizer, glvnd unloads Mesa's EGL/GLX vendor and DRI driver
// at exit, before LeakSanitizer reports, so allocations the driver keeps until
// exit show as "<unknown module>" and escape the driver-only suppressions
// (scripts/lsan-mesa.supp). Pinning the loaded driver libraries keeps their
// names in the report. Does nothing in other builds.
void pin_driver_libraries();

}  // namespace pv
