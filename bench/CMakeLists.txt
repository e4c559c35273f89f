# Google Benchmark programs, one per module: bench_<module> from bench/<module>_*.cpp.
# Results and the commands that made them live in docs/benchmarks.md.
# Only for the modules that are built (HNAV_HAVE_<MODULE>).
foreach(module core tsp explore features slam scene directions nbv)
  string(TOUPPER ${module} upper)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}_*.cpp)
  if(bench_sources AND HNAV_HAVE_${upper})
    add_executable(bench_${module} ${bench_sources})
    target_link_libraries(bench_${module} PRIVATE hnav::${module} benchmark::benchmark_main hnav_options)
    target_compile_definitions(bench_${module} PRIVATE HNAV_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       HNAV_BENCH_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
    set_target_properties(bench_${module} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  endif()
endforeach()
