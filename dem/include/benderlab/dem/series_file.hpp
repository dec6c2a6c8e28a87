#pragma once
// Named series of numbers with units in an HDF5 file: the recorded signals of a virtual bender
// test, or any other time series a run produces. Layout (format "benderlab series", version 1):
//   /series/<name>   1-D double dataset, attribute "unit"; /series attribute "names" lists them
//                    in order, one per line
//   /scalars/<name>  scalar double dataset, attribute "unit"; /scalars attribute "names" likewise
//   root attributes "format", "kind" (what the file holds, e.g. "virtual bender shot")
// Written under a temporary name and renamed, so a failure never leaves half a file.

#include <filesystem>
#include <string>
#include <vector>

namespace benderlab::dem {

struct NamedValues {
  std::string name;           // no '/' and no line break
  std::string unit;
  std::vector<double> values; // one value for a scalar
};

struct SeriesFile {
  std::string kind;
  std::vector<NamedValues> series;
  std::vector<NamedValues> scalars;
};

// Throws std::invalid_argument for a bad name or a scalar without exactly one value, and
// std::runtime_error naming the file when it cannot be written.
void write_series_file(const std::filesystem::path& file, const SeriesFile& content);
// Throws std::runtime_error naming the file and the reason (missing, not a series file, ...).
SeriesFile read_series_file(const std::filesystem::path& file);

} // namespace benderlab::dem
