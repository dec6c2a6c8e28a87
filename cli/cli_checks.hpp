#pragma once
// Option validators with messages a researcher can read ("must be a finite number > 0"), where
// CLI11's own print the whole double range.
#include <CLI/CLI.hpp>

namespace benderlab::cli {

extern const CLI::Validator positive_finite;
extern const CLI::Validator non_negative_finite;

// A finite number in [low, high] `unit`, the range a value of that kind can have; outside it the
// message names the range and, below it or above it, the likely mistake (e.g. a length in mm).
struct PlausibleRange {
  double low;
  double high;
  const char* unit;
  const char* hint_below = ""; // e.g. "a density in g/cm3? give kg/m3"
  const char* hint_above = ""; // e.g. "a length in mm? give m"
};
CLI::Validator plausible(PlausibleRange range);

// The ranges the lab-facing options share (the same number means the same thing everywhere).
// Down to micrometres: analyse also reads the virtual tests' shots (specimens of tens of um).
inline constexpr PlausibleRange travel_length_range{1e-7, 10.0, "m", "", "a length in mm? give it in m"};
inline constexpr PlausibleRange soil_density_range{100.0, 25000.0, "kg/m3", "a density in g/cm3 or t/m3? give it in kg/m3", ""};
inline constexpr PlausibleRange sampling_interval_range{1e-12, 1.0, "s", "", "an interval in us or ms? give it in s"};

} // namespace benderlab::cli
