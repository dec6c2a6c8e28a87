find_package(OpenMP REQUIRED COMPONENTS CXX)
benderlab_add_module(dem
  PUBLIC_DEPENDS Eigen3::Eigen
  PRIVATE_DEPENDS PkgConfig::HDF5 OpenMP::OpenMP_CXX)
# The engine never reads errno: without it, std::sqrt is one instruction with no error branch.
target_compile_options(benderlab_dem PRIVATE -fno-math-errno)
