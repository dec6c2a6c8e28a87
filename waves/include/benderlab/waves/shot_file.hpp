#pragma once
// A virtual shot in HDF5 (dem/series_file.hpp, kind "virtual bender shot"): series "time" (s),
// every trace channel in its unit ("input", receivers, their velocities, "wall_force") and
// "receiver_distance" (m, one per receiver in order); scalars "sample_interval" (s),
// "time_step" (s) and "peak_shear_strain" (1).

#include "benderlab/waves/bender_test.hpp"

#include <filesystem>

namespace benderlab::waves {

// Throws std::runtime_error naming the file when it cannot be written.
void write_shot_file(const VirtualShot& shot, const std::filesystem::path& file);

} // namespace benderlab::waves
