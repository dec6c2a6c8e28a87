benderlab_add_module(experiments
  PUBLIC_DEPENDS benderlab::dem
  PRIVATE_DEPENDS tomlplusplus::tomlplusplus)
