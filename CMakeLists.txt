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
option(PHONGVIEW_PYTHON "Build the Python module (python/, docs/python.md)" ON)

# Numerics must not change with optimisation flags: no fused multiply-add
# contraction anywhere (explicit std::fma is still used where we mean it).
add_compile_options(-ffp-contract=off)
if(PHONGVIEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The Python module is a shared object that links the same static libraries
# as the executable, so everything is compiled position-independent; without
# semantic interposition (no symbol of ours is ever replaced at load time)
# GCC inlines and calls within the libraries as it does for the executable.
if(PHONGVIEW_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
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
if(PHONGVIEW_PYTHON)
  add_subdirectory(python)
endif()
if(PHONGVIEW_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PHONGVIEW_BENCH)
  add_subdirectory(bench)
endif()

# Installing (cmake --install build --prefix P) and the Debian package (cd
# build && cpack -G DEB): the command, its man page, the example scenes and
# the Python module. The shaders are compiled into the binary; nothing else
# is read at run time but the scene and mesh files it is given.
include(GNUInstallDirs)
install(TARGETS phongview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(PV_MAN_GZ ${PROJECT_BINARY_DIR}/phongview.1.gz)
add_custom_command(OUTPUT ${PV_MAN_GZ}
  COMMAND gzip -9 -n -c ${PROJECT_SOURCE_DIR}/docs/phongview.1 > ${PV_MAN_GZ}
  DEPENDS ${PROJECT_SOURCE_DIR}/docs/phongview.1 VERBATIM)
add_custom_target(pv_man ALL DEPENDS ${PV_MAN_GZ})
install(FILES ${PV_MAN_GZ} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY assets/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/phongview/scenes)
install(FILES docs/python.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME phongview)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "viewer and offscreen renderer for the Phong lighting model")
set(CPACK_PACKAGE_CONTACT "phongview developers <phongview@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# The libraries it links are found by dpkg-shlibdeps; these it opens itself
# or needs otherwise: OSMesa (dlopen), Mesa's EGL vendor library and its llvmpipe driver,
# and the Python the module was built for, with numpy.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(PV_DEB_DEPENDS "libosmesa6, libegl-mesa0, libgl1-mesa-dri")
if(PHONGVIEW_PYTHON)
  math(EXPR PV_PY_NEXT "${PV_PYTHON_MINOR} + 1")
  string(APPEND PV_DEB_DEPENDS ", python3 (>= ${PV_PYTHON_MAJOR}.${PV_PYTHON_MINOR}~), "
         "python3 (<< ${PV_PYTHON_MAJOR}.${PV_PY_NEXT}~), python3-numpy")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${PV_DEB_DEPENDS}")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Renders scenes and meshes with the Phong lighting model, on screen or \
offscreen (EGL or OSMesa), and explains each pixel: the surface point, the vectors N, L, V, R and \
every term of the formula. Includes the Python module phongview.")
include(CPack)
