benderlab_add_module(dem
  PUBLIC_DEPENDS Eigen3::Eigen
  PRIVATE_DEPENDS PkgConfig::HDF5)
