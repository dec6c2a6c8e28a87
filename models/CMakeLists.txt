benderlab_add_module(models
  PRIVATE_DEPENDS GSL::gsl Eigen3::Eigen)
