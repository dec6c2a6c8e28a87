benderlab_add_module(signal
  PRIVATE_DEPENDS PkgConfig::FFTW3 GSL::gsl Eigen3::Eigen)
