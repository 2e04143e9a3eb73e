// The offscreen backends every render test runs on, and their test-name suffixes.
#pragma once
#include <gtest/gtest.h>

#include "context/gl_context.hpp"

namespace pv::test {

inline auto both_backends() { return ::testing::Values(OffscreenBackend::OSMesa, OffscreenBackend::EGL); }

inline std::string backend_test_name(const ::testing::TestParamInfo<OffscreenBackend>& p) {
  return p.param == OffscreenBackend::EGL ? "egl" : "osmesa";
}

}  // namespace pv::test

// Instantiates a TEST_P suite parameterised by OffscreenBackend on OSMesa and EGL.
#define PV_INSTANTIATE_ON_BOTH_BACKENDS(Suite) \
  INSTANTIATE_TEST_SUITE_P(Backends, Suite, ::pv::test::both_backends(), ::pv::test::backend_test_name)
