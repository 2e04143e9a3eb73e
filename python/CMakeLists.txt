# The Python module (docs/python.md): the build tree's python/phongview/ holds
# the pure Python half (__init__.py, copied from here) and the compiled
# _phongview, so that PYTHONPATH=build/python python3 -c "import phongview" works.
# It is built for Debian's own python3 (with Debian's pybind11 and numpy), not
# for whichever python3 comes first on PATH: PHONGVIEW_PYTHON_EXECUTABLE names another.
set(PHONGVIEW_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
  "The Python 3 the module is built for and tested with")
set(Python_EXECUTABLE ${PHONGVIEW_PYTHON_EXECUTABLE})
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT Python_EXECUTABLE STREQUAL PHONGVIEW_PYTHON_EXECUTABLE)
  message(FATAL_ERROR "found ${Python_EXECUTABLE}, not ${PHONGVIEW_PYTHON_EXECUTABLE}")
endif()
find_package(pybind11 2.6 CONFIG REQUIRED)

# The package's folder under an install prefix: Debian's python3 finds the
# packages of /usr in lib/python3/dist-packages (the .deb's place).
set(PHONGVIEW_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
  "Where cmake --install puts the phongview package, relative to the prefix")

set(PV_PY_OUT ${PROJECT_BINARY_DIR}/python/phongview)
pybind11_add_module(_phongview MODULE _phongview.cpp)
target_link_libraries(_phongview PRIVATE pv_api pv_warnings)
target_compile_definitions(_phongview PRIVATE PV_VERSION="${PROJECT_VERSION}")
set_target_properties(_phongview PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PV_PY_OUT})
configure_file(phongview/__init__.py ${PV_PY_OUT}/__init__.py COPYONLY)

install(TARGETS _phongview LIBRARY DESTINATION ${PHONGVIEW_PYTHON_INSTALL_DIR}/phongview COMPONENT python)
install(FILES phongview/__init__.py DESTINATION ${PHONGVIEW_PYTHON_INSTALL_DIR}/phongview COMPONENT python)

# The Debian package's dependency on this Python (the top level's CPack settings).
set(PV_PYTHON_MAJOR ${Python_VERSION_MAJOR} PARENT_SCOPE)
set(PV_PYTHON_MINOR ${Python_VERSION_MINOR} PARENT_SCOPE)
