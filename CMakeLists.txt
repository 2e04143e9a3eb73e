# phongview: a shader-based OpenGL viewer for the Phong lighting model.
cmake_minimum_required(VERSION 3.25)
project(phongview VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PHONGVIEW_WERROR "Treat warnings in phongview's own code as errors" OFF)
option(PHONGVIEW_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(PHONGVIEW_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(PHONGVIEW_TESTS "Build the tests" ON)
option(PHONGVIEW_BENCH "Build the benchmarks" ON)

# Numerics must not change with optimisation flags: no fused multiply-add
# contraction anywhere (explicit std::fma is still used where we mean it).
add_compile_options(-ffp-contract=off)
if(PHONGVIEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for phongview's own targets only (linked PRIVATE, never to glad).
add_library(pv_warnings INTERFACE)
target_compile_options(pv_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(pv_warnings INTERFACE -Wno-restrict)
endif()
if(PHONGVIEW_WERROR)
  target_compile_options(pv_warnings INTERFACE -Werror)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(TINYOBJ REQUIRED IMPORTED_TARGET tinyobjloader_double)

add_subdirectory(third_party)
add_subdirectory(src)
if(PHONGVIEW_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PHONGVIEW_BENCH)
  add_subdirectory(bench)
endif()
