# phongview's tests: unit (no GL), render (offscreen), gui (offscreen ImGui and Xvfb window).
find_package(GTest REQUIRED)
include(GoogleTest)

set(PV_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(PV_ASSETS ${PROJECT_SOURCE_DIR}/assets)

# Unit tests link only the GL-free core: the layering is checked by the linker.
file(GLOB PV_UNIT_TESTS CONFIGURE_DEPENDS unit/*.cpp)
add_executable(pv_unit_tests ${PV_UNIT_TESTS})
target_link_libraries(pv_unit_tests PRIVATE phongview_core GTest::gtest_main pv_warnings)
target_compile_definitions(pv_unit_tests PRIVATE PV_TEST_DATA="${PV_TEST_DATA}" PV_ASSETS="${PV_ASSETS}")
gtest_discover_tests(pv_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Render tests need an offscreen GL context (OSMesa and EGL on llvmpipe).
file(GLOB PV_RENDER_TESTS CONFIGURE_DEPENDS render/*.cpp)
if(PV_RENDER_TESTS)
  add_executable(pv_render_tests ${PV_RENDER_TESTS})
  target_link_libraries(pv_render_tests PRIVATE phongview_app GTest::gtest_main pv_warnings)
  target_compile_definitions(pv_render_tests PRIVATE PV_TEST_DATA="${PV_TEST_DATA}"
    PV_ASSETS="${PV_ASSETS}" PV_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/render_out")
  gtest_discover_tests(pv_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)
endif()

# GUI tests: ImGui panels on an offscreen context with synthetic input.
file(GLOB PV_GUI_TESTS CONFIGURE_DEPENDS gui/*.cpp)
if(PV_GUI_TESTS)
  add_executable(pv_gui_tests ${PV_GUI_TESTS})
  target_link_libraries(pv_gui_tests PRIVATE phongview_app GTest::gtest_main pv_warnings)
  target_compile_definitions(pv_gui_tests PRIVATE PV_TEST_DATA="${PV_TEST_DATA}"
    PV_ASSETS="${PV_ASSETS}" PV_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/gui_out")
  gtest_discover_tests(pv_gui_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui)
endif()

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
