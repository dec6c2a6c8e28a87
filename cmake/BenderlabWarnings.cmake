# Warning and sanitizer flags shared by every benderlab target.
add_library(benderlab_build_flags INTERFACE)
target_compile_options(benderlab_build_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough -Wmisleading-indentation -Wduplicated-cond -Wlogical-op
  # GCC 12 reports std::string concatenation inlined at -O2 as overlapping memcpy
  # (GCC bug 105651, a false positive fixed in GCC 13), so -Wrestrict is off.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  $<$<BOOL:${BENDERLAB_WERROR}>:-Werror>)
if(BENDERLAB_SANITIZE)
  target_compile_options(benderlab_build_flags INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(benderlab_build_flags INTERFACE -fsanitize=address,undefined)
endif()
