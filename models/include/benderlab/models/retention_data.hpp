#pragma once
// Water volumes measured along one drying-wetting cycle of the hanging-water-column test
// (thesis §2.2.3 stage 5 and Figure 2.4), and their CSV input.
//
// CSV: a header line naming the columns, then one row per equilibrium step; blank lines and lines
// starting with '#' are skipped, columns the reader does not know are ignored. Exactly one column
// of each of these kinds (names are case-insensitive; the unit suffix converts to SI here):
//   where:  reservoir_height_m | reservoir_height_cm | reservoir_height_mm
//             (top of specimen to reservoir water level, positive when the water is below the top)
//           suction_pa | suction_kpa
//             (the specimen's average suction: the suction at mid-height)
//   water:  water_volume_m3 | water_volume_cm3 | water_mass_kg | water_mass_g
//             (water held by the specimen; a mass is turned into a volume with the specimen's
//             water density)
//   path:   drying | wetting  (the drying rows first, then the wetting rows that follow them)
// e.g.
//   reservoir_height_m,water_volume_m3,path
//   0.10,3.09e-4,drying
// Bad input is a std::invalid_argument whose message starts with file:line:column.
#include "benderlab/models/specimen_water.hpp"

#include <cstddef>
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace benderlab::models {

struct WaterVolumeMeasurement {
  double reservoir_height_m = 0.0;
  double water_volume_m3 = 0.0;
};

struct RetentionData {
  std::vector<WaterVolumeMeasurement> drying;  // main drying path, in file order
  std::vector<WaterVolumeMeasurement> wetting; // the wetting path that follows it, in file order
};

// The start of the wetting path: the largest reservoir height of the drying path (the highest
// suction each point of the specimen reached, which its scanning curve remembers).
WettingStart wetting_start(const RetentionData& data, std::size_t slices = 4);

RetentionData read_retention_csv(const std::filesystem::path& file, const Specimen& specimen);

// The same from any stream; `source_name` leads the error messages in place of the file name.
RetentionData parse_retention_csv(std::istream& text, const std::string& source_name,
                                  const Specimen& specimen);

} // namespace benderlab::models
