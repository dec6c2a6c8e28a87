cmake_minimum_required(VERSION 3.25)
project(benderlab
  VERSION 0.1.0
  DESCRIPTION "Virtual bender-element laboratory: clay DEM, virtual bender tests, signal analysis, G0 models"
  LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BENDERLAB_WERROR "Treat compiler warnings as errors" OFF)
option(BENDERLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BENDERLAB_BUILD_TESTS "Build the Catch2 tests" ON)
option(BENDERLAB_BUILD_BENCH "Build the Google Benchmark programs when the library is found" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(BenderlabWarnings)
include(BenderlabDependencies)
include(BenderlabModule)

configure_file(cmake/version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/benderlab/version.hpp" @ONLY)

add_subdirectory(signal)
add_subdirectory(models)
add_subdirectory(dem)
add_subdirectory(waves)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/experiments/CMakeLists.txt")
  add_subdirectory(experiments)
endif()
add_subdirectory(cli)

if(BENDERLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(BENDERLAB_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is not built")
  endif()
endif()

include(BenderlabPackage)
