find_package(Catch2 2 REQUIRED)
include(Catch)

# Catch2 v2 needs its main() compiled once; every test program reuses the object, together with
# the helpers all modules' tests share (scratch folders).
add_library(benderlab_catch_main OBJECT catch_main.cpp scratch_folder.cpp)
target_link_libraries(benderlab_catch_main PUBLIC Catch2::Catch2)

# Sanitizer builds: leaks that third-party libraries keep until exit are not ours (the programs
# that plot load them). One variable per program: catch_discover_tests passes a single value.
set(sanitizer_environment "")
if(BENDERLAB_SANITIZE)
  set(sanitizer_environment "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp")
endif()
# OpenMP threads that spin while they wait starve each other when ctest runs programs side by side
# on few cores; passive waiting keeps the multi-threaded DEM tests quick there.
set(dem_environment "OMP_WAIT_POLICY=passive")
set(waves_environment "OMP_WAIT_POLICY=passive")

# One test program per module, from tests/<module>/*.cpp, each TEST_CASE a ctest test, run with
# the environment `${module}_environment` when set, else the sanitizer one.
function(benderlab_add_test_program module)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp")
  add_executable(test_${module} ${sources} $<TARGET_OBJECTS:benderlab_catch_main>)
  target_link_libraries(test_${module} PRIVATE ${ARGN} Catch2::Catch2 benderlab_build_flags)
  target_include_directories(test_${module} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(test_${module} PRIVATE
    BENDERLAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    BENDERLAB_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  set(environment "${sanitizer_environment}")
  if(DEFINED ${module}_environment)
    set(environment "${${module}_environment}")
  endif()
  catch_discover_tests(test_${module} TEST_PREFIX "${module}: " PROPERTIES ENVIRONMENT "${environment}")
endfunction()

benderlab_add_test_program(signal benderlab::signal)
benderlab_add_test_program(models benderlab::models)
benderlab_add_test_program(dem benderlab::dem)
benderlab_add_test_program(waves benderlab::waves benderlab::dem Eigen3::Eigen)
if(TARGET benderlab::experiments)
  benderlab_add_test_program(experiments benderlab::experiments benderlab::dem tomlplusplus::tomlplusplus)
  target_compile_definitions(test_experiments PRIVATE BENDERLAB_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/experiments")
endif()
benderlab_add_test_program(cli benderlab::signal benderlab::models nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE BENDERLAB_CLI="$<TARGET_FILE:benderlab>"
  BENDERLAB_VERSION="${PROJECT_VERSION}" BENDERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli benderlab)

# Installs the build into a scratch prefix and builds a tiny project against it with
# find_package(benderlab), so the exported package is checked, not assumed.
add_test(NAME "package: find_package(benderlab) from an installed tree"
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-check
    -DSANITIZE=${BENDERLAB_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_installed_package.cmake)
