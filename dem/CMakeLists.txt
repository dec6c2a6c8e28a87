find_package(OpenMP REQUIRED COMPONENTS CXX)
benderlab_add_module(dem
  PUBLIC_DEPENDS Eigen3::Eigen
  PRIVATE_DEPENDS PkgConfig::HDF5 OpenMP::OpenMP_CXX)
# The engine never reads errno: without it, std::sqrt is one instruction with no error branch.
# No floating-point contraction: the bond loop's lanes (src/lanes.hpp) must round as the
# one-contact law does, also in a build with -march flags that bring fused multiply-add.
# -Wno-psabi: the lanes are 32-byte vectors passed between inlined helpers only, so the note that
# their calling convention differs with and without AVX concerns no call that exists.
target_compile_options(benderlab_dem PRIVATE -fno-math-errno -ffp-contract=off -Wno-psabi)
