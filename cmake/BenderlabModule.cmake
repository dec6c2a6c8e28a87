# benderlab_add_module(NAME DEPENDS <targets...>)
# Declares the library benderlab_<NAME> (alias benderlab::<NAME>) from <NAME>/src/*.cpp with
# public headers in <NAME>/include/benderlab/<NAME>/. Sources are globbed so that adding a file
# is one step; CONFIGURE_DEPENDS makes the build notice new files.
function(benderlab_add_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
  set(target benderlab_${name})
  add_library(${target} ${sources})
  add_library(benderlab::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME benderlab_${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target}
    PUBLIC ${ARG_PUBLIC_DEPENDS}
    PRIVATE ${ARG_PRIVATE_DEPENDS} $<BUILD_INTERFACE:benderlab_build_flags>)
  install(TARGETS ${target} EXPORT benderlabTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
