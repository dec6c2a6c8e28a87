# Google Benchmark programs (not part of ctest): bench_<name> from bench/<name>.cpp.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE benderlab::signal benderlab::models benderlab::dem
    benderlab::waves benchmark::benchmark benderlab_build_flags)
endforeach()
