# phongview's libraries, one per layer (docs/architecture.md). Each links only
# the layers it uses, so a call against the graph fails to link, and
# scripts/check-layers.sh checks the includes against the same graph:
#   base                      errors, quoting, vocabulary types, two threads
#   geometry   -> base                 polygons, normals, the weld, cuts
#   scene      -> geometry base        the scene model
#   io         -> scene                scene files, mesh files, output files
#   analysis   -> scene                effects, coincident faces, shadows, depth
#   lighting   -> scene                the Phong function
#   reference  -> lighting             the double-precision oracle
#   context    -> base                 OSMesa, EGL, the GLFW window
#   gl         -> context              handles, framebuffers, programs
#   render     -> gl reference analysis io
#   ui         -> render               viewer     -> ui
#   report     -> render               cli        -> viewer report
#   (cli's api.cpp and what it uses form pv_api, -> render: the Python module's part)
# Everything up to reference, io and analysis is GL-free; the unit tests link
# only that much.

function(pv_layer name)
  cmake_parse_arguments(L "" "" "PUBLIC;PRIVATE;SOURCES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${name}/*.cpp)
  add_library(pv_${name} STATIC ${sources} ${L_SOURCES})
  target_include_directories(pv_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(pv_${name} PUBLIC ${L_PUBLIC} PRIVATE pv_warnings ${L_PRIVATE})
endfunction()

pv_layer(base PUBLIC Threads::Threads)
pv_layer(geometry PUBLIC pv_base glm::glm)
target_compile_definitions(pv_geometry PUBLIC GLM_ENABLE_EXPERIMENTAL)
pv_layer(scene PUBLIC pv_geometry pv_base)
pv_layer(io PUBLIC pv_scene nlohmann_json::nlohmann_json PRIVATE PkgConfig::TINYOBJ Threads::Threads)
pv_layer(analysis PUBLIC pv_scene PRIVATE Threads::Threads)
pv_layer(lighting PUBLIC pv_scene)
pv_layer(reference PUBLIC pv_lighting PRIVATE Threads::Threads)
add_library(phongview_core INTERFACE)  # the GL-free core, what unit tests link
target_link_libraries(phongview_core INTERFACE pv_reference pv_io pv_analysis)

# Contexts: OSMesa (opened with dlopen on first use; only its header is
# needed here), EGL and the GLFW window.
pv_layer(context PUBLIC pv_base PRIVATE OpenGL::EGL PkgConfig::GLFW ${CMAKE_DL_LIBS})
target_include_directories(pv_context PRIVATE ${OSMESA_INCLUDE_DIRS})

# GL: the glad loader, handles, framebuffers, programs.
pv_layer(gl PUBLIC pv_context pv_glad)

# Shaders embedded as strings at build time, compiled into render.
file(GLOB PV_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
  ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.geom ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(PV_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
string(REPLACE ";" "|" PV_SHADER_LIST "${PV_SHADER_FILES}")
add_custom_command(OUTPUT ${PV_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${PV_SHADERS_CPP} "-DFILES=${PV_SHADER_LIST}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${PV_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders" VERBATIM)
pv_layer(render PUBLIC pv_gl pv_reference pv_analysis pv_io PRIVATE PNG::PNG SOURCES ${PV_SHADERS_CPP})
add_library(phongview_gl INTERFACE)  # offscreen rendering without the UI
target_link_libraries(phongview_gl INTERFACE pv_render)

pv_layer(ui PUBLIC pv_render pv_imgui)
pv_layer(viewer PUBLIC pv_ui PRIVATE PkgConfig::GLFW)
pv_layer(report PUBLIC pv_render)

# What the commands compute, as values (cli/api.hpp) and the pieces of the
# command line it needs: the CLI prints them, the Python module returns them.
# Below the viewer, so that the module links no UI.
set(PV_API_SOURCES cli/api.cpp cli/cli_args.cpp cli/json_out.cpp cli/normals_explain.cpp)
add_library(pv_api STATIC ${PV_API_SOURCES})
target_include_directories(pv_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pv_api PUBLIC pv_render PRIVATE pv_warnings)

file(GLOB PV_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
list(FILTER PV_CLI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
list(TRANSFORM PV_API_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM PV_CLI_SOURCES ${PV_API_SOURCES})
add_library(pv_cli STATIC ${PV_CLI_SOURCES})
target_include_directories(pv_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pv_cli PUBLIC pv_api pv_viewer pv_report PRIVATE pv_warnings)
target_compile_definitions(pv_cli PRIVATE PV_VERSION="${PROJECT_VERSION}")  # phongview --version
add_library(phongview_app INTERFACE)  # everything, for the GL and GUI tests
target_link_libraries(phongview_app INTERFACE pv_cli)

add_executable(phongview cli/main.cpp)
target_link_libraries(phongview PRIVATE pv_cli pv_warnings)
set_target_properties(phongview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
