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

# Tools of the benchmarks (not benchmarks themselves, so not named bench_*): the runner that
# times commands in turn, and the generator benchmark's two baselines.
add_executable(in_turn tools/in_turn.cpp)
add_executable(course_writer tools/course_writer.cpp)
target_link_libraries(course_writer PRIVATE cg_primitives)
add_executable(raw_write tools/raw_write.cpp)
# The float benchmark compares the formatter in use with the one it replaced and with libfmt's
# and libstdc++'s own.
find_package(fmt REQUIRED)
target_sources(bench_float_text_bench PRIVATE tools/exact_float_text.cpp)
target_link_libraries(bench_float_text_bench PRIVATE fmt::fmt-header-only)
