# Google Benchmark programs (not part of ctest): bench_<name> from bench/<name>.cpp.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE benderlab::signal benderlab::models benderlab::dem
    benderlab::waves benchmark::benchmark benderlab_build_flags)
endforeach()

# The benderlab half of the LAMMPS comparison (bench/peers/compare_lammps.sh): a plain program that
# runs a packing file for a number of steps and prints its throughput.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/peers/benderlab_granular.cpp")
  add_executable(benderlab_granular peers/benderlab_granular.cpp)
  target_link_libraries(benderlab_granular PRIVATE benderlab::dem benderlab_build_flags)
endif()
