# phongview's tests: unit (no GL), render (offscreen), gui (offscreen ImGui and Xvfb window).
find_package(GTest REQUIRED)
include(GoogleTest)

set(PV_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

# The tests are most of the build, so three things keep their compile short:
# their own code (not the code under test, which keeps its flags) is optimised
# at -O1, the headers nearly every test includes are compiled once per test
# binary, and several test files go to one compiler run (a unity build; each
# file keeps its helpers in a namespace named after it). A larger batch
# compiles the shared headers fewer times but leaves fewer compiler runs to
# spread over the cores: time a clean build of the three test binaries when
# changing it.
set(PV_TEST_OPT $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
set(PV_TEST_PCH <gtest/gtest.h> <nlohmann/json.hpp> <glm/glm.hpp> <glm/gtc/matrix_transform.hpp>
  <algorithm> <array> <cmath> <cstdint> <cstdio> <cstdlib> <cstring> <filesystem> <fstream>
  <random> <sstream> <string> <vector>)
# Through a precompiled header GCC 12 reports std::string's inlined copies as
# out of bounds (the false positives of GCC bug 105329, no longer recognised as
# inside a system header); the two warnings are off for the test binaries only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(PV_TEST_PCH_FLAGS -Wno-array-bounds -Wno-stringop-overflow)
endif()
set(PV_ASSETS ${PROJECT_SOURCE_DIR}/assets)
set(PV_TEST_UNITY_BATCH 8)  # test files to a compiler run

# Unit tests link only the GL-free core: the layering is checked by the linker.
file(GLOB PV_UNIT_TESTS CONFIGURE_DEPENDS unit/*.cpp)
add_executable(pv_unit_tests ${PV_UNIT_TESTS})
target_link_libraries(pv_unit_tests PRIVATE phongview_core GTest::gtest_main pv_warnings)
target_compile_definitions(pv_unit_tests PRIVATE PV_TEST_DATA="${PV_TEST_DATA}" PV_ASSETS="${PV_ASSETS}")
target_precompile_headers(pv_unit_tests PRIVATE ${PV_TEST_PCH})
set_target_properties(pv_unit_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${PV_TEST_UNITY_BATCH})
target_compile_options(pv_unit_tests PRIVATE ${PV_TEST_OPT} ${PV_TEST_PCH_FLAGS})
gtest_discover_tests(pv_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# A GoogleTest binary of every .cpp in DIR that needs a GL context; LABEL
# names its CTest label and its output folder (failure images).
function(pv_gl_test_binary target dir label)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE phongview_app GTest::gtest_main pv_warnings)
  target_compile_definitions(${target} PRIVATE PV_TEST_DATA="${PV_TEST_DATA}" PV_ASSETS="${PV_ASSETS}"
    PV_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/${label}_out")
  target_precompile_headers(${target} PRIVATE ${PV_TEST_PCH})
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${PV_TEST_UNITY_BATCH})
  target_compile_options(${target} PRIVATE ${PV_TEST_OPT} ${PV_TEST_PCH_FLAGS})
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
endfunction()

# Render tests need an offscreen GL context (OSMesa and EGL on llvmpipe).
pv_gl_test_binary(pv_render_tests render render)
# GUI tests: ImGui panels on an offscreen context with synthetic input.
pv_gl_test_binary(pv_gui_tests gui gui)

# Command-line tests: shell scripts in cli/ run against the built binary.
file(GLOB PV_CLI_TESTS CONFIGURE_DEPENDS cli/*.sh)
foreach(t ${PV_CLI_TESTS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${t} $<TARGET_FILE:phongview> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endforeach()

# libFuzzer targets for the scene loader and mesh readers (clang; scripts/fuzz.sh).
if(PHONGVIEW_FUZZ)
  add_subdirectory(fuzz)
endif()

# The Python module's tests (pytest), run with the Python it is built for,
# one CTest test per file: the module's results against the command's.
if(PHONGVIEW_PYTHON)
  file(GLOB PV_PY_TESTS CONFIGURE_DEPENDS python/test_*.py)
  foreach(t ${PV_PY_TESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python.${name} COMMAND ${PHONGVIEW_PYTHON_EXECUTABLE} -m pytest ${t} -q -p no:cacheprovider
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PHONGVIEW_EXE=$<TARGET_FILE:phongview>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
