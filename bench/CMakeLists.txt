# Benchmarks: every bench/*_bench.cpp becomes an executable bench_<name>, built with the project
# but never run by the tests. bench/run.sh runs them all and prints the figures.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE cg_primitives)
  if(TARGET cg_engine_core)
    target_link_libraries(bench_${name} PRIVATE cg_engine_core)
  endif()
  if(TARGET cg_headless_osmesa)
    target_link_libraries(bench_${name} PRIVATE cg_headless_osmesa)
  endif()
  target_compile_definitions(bench_${name} PRIVATE CG_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                CG_BENCH_BINARY_DIR="${PROJECT_BINARY_DIR}")
endforeach()
