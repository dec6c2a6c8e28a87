#pragma once
// A PNG of one or more y(x) series (lines or markers), for the model outputs: retention curves,
// G0 against suction, intergranular stress against suction.
#include <filesystem>
#include <string>
#include <vector>

namespace benderlab::cli {

struct XySeries {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  bool markers = false; // measured points as markers, model curves as lines
};

struct XyPlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<XySeries> series;
};

// Written under a temporary name and renamed; throws std::runtime_error naming the file.
void write_xy_plot(const XyPlot& plot, const std::filesystem::path& png);

} // namespace benderlab::cli
