#pragma once
// Kernels are compiled for every combination of their compile-time switches; this picks the one
// for the switches of a run.

namespace benderlab::dem {

// The instance of a kernel compiled for run-time switches: `pick` is a template lambda that takes
// them, in order, as compile-time booleans.
template <bool... Chosen, typename Pick> auto compiled_for(Pick pick) {
  return pick.template operator()<Chosen...>();
}
template <bool... Chosen, typename Pick, typename... Switches>
auto compiled_for(Pick pick, bool next, Switches... rest) {
  return next ? compiled_for<Chosen..., true>(pick, rest...) : compiled_for<Chosen..., false>(pick, rest...);
}

} // namespace benderlab::dem
