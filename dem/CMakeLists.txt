find_package(OpenMP REQUIRED COMPONENTS CXX)
benderlab_add_module(dem
  PUBLIC_DEPENDS Eigen3::Eigen
  PRIVATE_DEPENDS PkgConfig::HDF5 OpenMP::OpenMP_CXX)
