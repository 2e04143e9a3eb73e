# phongview's libraries, layered: core (no GL) <- gl/render/context <- ui <- app.

# Geometry, lighting and scene: GLM and parsers only, no GL. Unit tests link only this.
file(GLOB PV_CORE_SOURCES CONFIGURE_DEPENDS
  geometry/*.cpp lighting/*.cpp scene/*.cpp)
add_library(phongview_core STATIC ${PV_CORE_SOURCES})
target_include_directories(phongview_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phongview_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json
  PRIVATE pv_warnings PkgConfig::TINYOBJ Threads::Threads)
target_compile_definitions(phongview_core PUBLIC GLM_ENABLE_EXPERIMENTAL)

# Shaders embedded as strings at build time.
file(GLOB PV_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
  ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(PV_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
string(REPLACE ";" "|" PV_SHADER_LIST "${PV_SHADER_FILES}")
add_custom_command(OUTPUT ${PV_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${PV_SHADERS_CPP} "-DFILES=${PV_SHADER_LIST}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${PV_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders" VERBATIM)

# GL: the only code that includes glad. Render: scene -> buffers -> passes.
# Context: OSMesa, EGL (GLFW lives with the window in phongview_window).
file(GLOB PV_GL_SOURCES CONFIGURE_DEPENDS gl/*.cpp render/*.cpp context/osmesa*.cpp
  context/egl*.cpp context/offscreen*.cpp context/gl_context*.cpp)
add_library(phongview_gl STATIC ${PV_GL_SOURCES} ${PV_SHADERS_CPP})
target_link_libraries(phongview_gl
  PUBLIC phongview_core pv_glad
  PRIVATE pv_warnings OpenGL::EGL PNG::PNG ${CMAKE_DL_LIBS})
# OSMesa is opened with dlopen on first use (osmesa_context.cpp); only its header is needed here.
target_include_directories(phongview_gl PRIVATE ${OSMESA_INCLUDE_DIRS})

# Window and UI: GLFW and Dear ImGui.
file(GLOB PV_WINDOW_SOURCES CONFIGURE_DEPENDS ui/*.cpp context/glfw*.cpp)
add_library(phongview_window STATIC ${PV_WINDOW_SOURCES})
target_link_libraries(phongview_window
  PUBLIC phongview_gl pv_imgui
  PRIVATE pv_warnings PkgConfig::GLFW)

file(GLOB PV_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
list(FILTER PV_APP_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(phongview_app STATIC ${PV_APP_SOURCES})
target_link_libraries(phongview_app PUBLIC phongview_window PRIVATE pv_warnings)
add_executable(phongview app/main.cpp)
target_link_libraries(phongview PRIVATE phongview_app pv_warnings)
set_target_properties(phongview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
