#include <catch2/catch.hpp>

#include "benderlab/models/retention_data.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace benderlab::models;
using Catch::Contains;

namespace {

RetentionData parse(const std::string& text, const Specimen& specimen = {}) {
  std::istringstream stream(text);
  return parse_retention_csv(stream, "cycle.csv", specimen);
}

} // namespace

TEST_CASE("retention CSV splits drying and wetting rows in file order", "[retention_data]") {
  const RetentionData data = parse("# hanging water column, 10 kPa cell pressure\r\n"
                                   "time_min, Reservoir_Height_M ,water_volume_m3,path\r\n"
                                   "0,0.10,3.0e-4,drying\r\n"
                                   "\r\n"
                                   "30,0.50,2.0e-4,Drying\r\n"
                                   "90,0.30,2.2e-4,wetting\r\n");
  REQUIRE(data.drying.size() == 2);
  REQUIRE(data.wetting.size() == 1);
  CHECK(data.drying[0].reservoir_height_m == 0.10);
  CHECK(data.drying[1].water_volume_m3 == 2.0e-4);
  CHECK(data.wetting[0].reservoir_height_m == 0.30);
  CHECK(data.wetting[0].water_volume_m3 == 2.2e-4);
}

TEST_CASE("retention CSV converts cm g kPa and the average suction to SI", "[retention_data]") {
  Specimen specimen;
  specimen.water_density_kg_per_m3 = 998.0;
  const RetentionData heights = parse("reservoir_height_cm,water_mass_g,path\n"
                                      "40,299.4,drying\n",
                                      specimen);
  CHECK(heights.drying[0].reservoir_height_m == Approx(0.40).epsilon(1e-15));
  CHECK(heights.drying[0].water_volume_m3 == Approx(0.2994 / 998.0).epsilon(1e-15));
  // Average suction = suction at mid-height: H = s / (rho_w g) + h / 2.
  const RetentionData suctions = parse("suction_kpa,water_volume_cm3,path\n"
                                       "4.89,250,drying\n",
                                       specimen);
  CHECK(suctions.drying[0].reservoir_height_m ==
        Approx(4890.0 / (998.0 * 9.81) + 0.0625).epsilon(1e-15));
  CHECK(suctions.drying[0].water_volume_m3 == Approx(250e-6).epsilon(1e-15));
  const RetentionData pascals =
      parse("suction_pa,water_mass_kg,path\n-500,0.3,wetting\n", specimen);
  CHECK(pascals.wetting[0].reservoir_height_m ==
        Approx(-500.0 / (998.0 * 9.81) + 0.0625).epsilon(1e-15));
  CHECK(pascals.wetting[0].water_volume_m3 == Approx(0.3 / 998.0).epsilon(1e-15));
}

TEST_CASE("wetting starts from the deepest reservoir position of the drying path",
          "[retention_data]") {
  const RetentionData data = parse("reservoir_height_m,water_volume_m3,path\n"
                                   "0.2,3e-4,drying\n0.9,1e-4,drying\n0.8,1.1e-4,drying\n"
                                   "0.5,1.5e-4,wetting\n");
  const WettingStart start = wetting_start(data, 6);
  CHECK(start.end_of_drying_reservoir_height_m == 0.9);
  CHECK(start.slices == 6);
  CHECK(wetting_start(data).slices == 4);
  CHECK_THROWS_WITH(wetting_start(RetentionData{}), Contains("no drying measurements"));
}

TEST_CASE("retention CSV header errors name the file line and column", "[retention_data]") {
  CHECK_THROWS_WITH(parse(""), Contains("cycle.csv: no header line"));
  CHECK_THROWS_WITH(parse("# only a comment\nwater_volume_m3,path\n"),
                    Contains("cycle.csv:2:1:") && Contains("reservoir_height_m"));
  CHECK_THROWS_WITH(parse("reservoir_height_m,path\n"),
                    Contains("cycle.csv:1:1:") && Contains("water_mass_kg"));
  CHECK_THROWS_WITH(parse("reservoir_height_m,water_volume_m3\n"), Contains("none of path"));
  CHECK_THROWS_WITH(parse("reservoir_height_m,water_volume_m3,suction_kpa,path\n"),
                    Contains("cycle.csv:1:36:") &&
                        Contains("'suction_kpa' repeats the column 'reservoir_height_m'"));
  CHECK_THROWS_WITH(parse("reservoir_height_m,water_volume_m3,path\n"),
                    Contains("cycle.csv: no data rows"));
}

TEST_CASE("retention CSV row errors name the file line and column", "[retention_data]") {
  const std::string header = "reservoir_height_m,water_volume_m3,path\n";
  CHECK_THROWS_WITH(parse(header + "0.1,3e-4,drying\n0.2, abc,drying\n"),
                    Contains("cycle.csv:3:6: expected a number for water_volume_m3, found 'abc'"));
  CHECK_THROWS_WITH(parse(header + "0.1,3e-4\n"),
                    Contains("cycle.csv:2:9: expected 3 fields as in the header, found 2"));
  CHECK_THROWS_WITH(parse(header + "0.1,3e-4,drying,9\n"), Contains("cycle.csv:2:17:"));
  CHECK_THROWS_WITH(parse(header + "0.1,3e-4,dry\n"),
                    Contains("cycle.csv:2:10: expected path drying or wetting, found 'dry'"));
  CHECK_THROWS_WITH(parse(header + "0.1,-3e-4,drying\n"),
                    Contains("cycle.csv:2:5: expected water_volume_m3 >= 0"));
  CHECK_THROWS_WITH(parse(header + "0.1,,drying\n"), Contains("cycle.csv:2:5:"));
  CHECK_THROWS_WITH(parse(header + "0.1,3e-4,drying\n0.05,3.1e-4,wetting\n0.3,2e-4,drying\n"),
                    Contains("cycle.csv:4:1: a drying row after the wetting path"));
}

TEST_CASE("retention CSV file reads back the values written to it", "[retention_data]") {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "benderlab_test_retention_data.csv";
  {
    std::ofstream out(file);
    out << "reservoir_height_m,water_volume_m3,path\n"
        << "0.35,2.9876543210987654e-4,drying\n"
        << "0.15,3.0123456789012345e-4,wetting\n";
  }
  const RetentionData data = read_retention_csv(file, Specimen{});
  std::filesystem::remove(file);
  REQUIRE(data.drying.size() == 1);
  CHECK(data.drying[0].water_volume_m3 == 2.9876543210987654e-4);
  CHECK(data.wetting[0].reservoir_height_m == 0.15);
  CHECK_THROWS_WITH(read_retention_csv(file, Specimen{}), Contains("cannot open the file"));
}
