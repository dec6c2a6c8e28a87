#pragma once
// PNG picture of one analysed shot: raw and processed input (top) and output (bottom), with
// every method's pick marked, so a person can see where each travel time was taken.
#include "benderlab/signal/trace.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace benderlab::cli {

struct PickMark {
  std::string label;
  double input_time_s;  // reference instant on the input; NaN when the method has none
  double output_time_s; // arrival instant on the output
};

struct ShotPlot {
  std::string title;
  const signal::Trace* raw;
  const signal::Trace* processed;
  std::string input_channel;
  std::string output_channel;
  std::vector<PickMark> picks;
};

// Writes the picture to a temporary name beside `png` and renames it, so a failed plot never
// leaves a half-written file. Throws std::runtime_error naming the file on failure.
void write_shot_plot(const ShotPlot& plot, const std::filesystem::path& png);

} // namespace benderlab::cli
