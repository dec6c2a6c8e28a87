#include "benderlab/waves/shot_file.hpp"

#include "benderlab/dem/series_file.hpp"

namespace benderlab::waves {

void write_shot_file(const VirtualShot& shot, const std::filesystem::path& file) {
  dem::SeriesFile content;
  content.kind = "virtual bender shot";
  std::vector<double> time(shot.trace.size());
  for (std::size_t k = 0; k < time.size(); ++k) time[k] = shot.trace.time(k);
  content.series.push_back({"time", "s", std::move(time)});
  for (const signal::Channel& c : shot.trace.channels()) content.series.push_back({c.name, c.unit, c.values});
  content.series.push_back({"receiver_distance", "m", shot.receiver_distance_m});
  content.scalars = {{"sample_interval", "s", {shot.trace.dt()}},
                     {"time_step", "s", {shot.time_step_s}},
                     {"peak_shear_strain", "1", {shot.peak_shear_strain}}};
  dem::write_series_file(file, content);
}

} // namespace benderlab::waves
