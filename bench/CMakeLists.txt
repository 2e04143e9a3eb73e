# Benchmarks (Google Benchmark) and the tools the benchmark scripts use (docs/performance.md).
find_package(benchmark REQUIRED)
file(GLOB PV_CORE_BENCH CONFIGURE_DEPENDS core_*.cpp)
if(PV_CORE_BENCH)
  add_executable(pv_bench_core ${PV_CORE_BENCH})
  target_link_libraries(pv_bench_core PRIVATE phongview_core benchmark::benchmark pv_warnings)
endif()
file(GLOB PV_GL_BENCH CONFIGURE_DEPENDS gl_*.cpp)
if(PV_GL_BENCH)
  add_executable(pv_bench_gl ${PV_GL_BENCH})
  # The legacy baseline calls OSMesa directly (a compatibility-profile context).
  # libOSMesa comes first so that its GL entry points, not glvnd's, serve the legacy calls.
  target_link_libraries(pv_bench_gl PRIVATE PkgConfig::OSMESA phongview_gl benchmark::benchmark pv_warnings)
endif()
# The benchmark meshes (bench/bench_vs_f3d.py): the UV sphere in each format.
add_executable(pv_make_mesh make_mesh_main.cpp)
target_link_libraries(pv_make_mesh PRIVATE pv_geometry pv_warnings)
# The effect analysis alone, in wall and CPU time.
add_executable(pv_analysis_time analysis_time_main.cpp)
target_link_libraries(pv_analysis_time PRIVATE pv_analysis pv_io pv_warnings)
