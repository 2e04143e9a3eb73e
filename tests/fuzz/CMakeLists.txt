# libFuzzer targets (clang only): the scene loader, each mesh reader, the
# command line's argument reader and the GL-free render pipeline.
# Built when PHONGVIEW_FUZZ=ON; scripts/fuzz.sh configures and runs them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PHONGVIEW_FUZZ needs clang (CXX=clang++-14)")
endif()

# The code under test gets coverage instrumentation and the same sanitizers.
foreach(layer base geometry scene io analysis lighting reference)
  target_compile_options(pv_${layer} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endforeach()

set(PV_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

add_executable(fuzz_scene_json fuzz_scene_json.cpp)
target_link_libraries(fuzz_scene_json PRIVATE phongview_core pv_warnings)
target_compile_options(fuzz_scene_json PRIVATE ${PV_FUZZ_FLAGS})
target_link_options(fuzz_scene_json PRIVATE ${PV_FUZZ_FLAGS})

foreach(fmt obj ply stl off)
  add_executable(fuzz_mesh_${fmt} fuzz_mesh.cpp)
  target_link_libraries(fuzz_mesh_${fmt} PRIVATE phongview_core pv_warnings)
  target_compile_definitions(fuzz_mesh_${fmt} PRIVATE PV_FUZZ_MESH_EXT="${fmt}")
  target_compile_options(fuzz_mesh_${fmt} PRIVATE ${PV_FUZZ_FLAGS})
  target_link_options(fuzz_mesh_${fmt} PRIVATE ${PV_FUZZ_FLAGS})
endforeach()

# The argument reader is compiled in from cli/ (the rest of that layer needs GL).
add_executable(fuzz_cli_args fuzz_cli_args.cpp ${PROJECT_SOURCE_DIR}/src/cli/cli_args.cpp)
target_include_directories(fuzz_cli_args PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_executable(fuzz_pipeline fuzz_pipeline.cpp)
foreach(t fuzz_cli_args fuzz_pipeline)
  target_link_libraries(${t} PRIVATE phongview_core pv_warnings)
  target_compile_options(${t} PRIVATE ${PV_FUZZ_FLAGS})
  target_link_options(${t} PRIVATE ${PV_FUZZ_FLAGS})
endforeach()
