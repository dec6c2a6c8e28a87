// Tektronix TDS/TBS per-channel files, their pairing into shots, and the MSO/DPO layout.
// Expected numbers are those tests/data/scope/make_fixtures.py writes.
#include <catch2/catch.hpp>

#include "test_data.hpp"

#include "benderlab/signal/io/scope_reader.hpp"
#include "benderlab/signal/io/shot.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace io = benderlab::signal::io;
using benderlab::signal::Trace;
using benderlab::test::scope_fixture;

namespace {

std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

} // namespace

TEST_CASE("Tektronix TDS file reads its one channel and the metadata beside it",
          "[read][tektronix]") {
  const Trace t = io::read_scope_file(scope_fixture("F0007CH1.CSV")); // CRLF line ends
  CHECK(io::detect_layout(text_of(scope_fixture("F0007CH1.CSV"))) == "tektronix-tds");
  REQUIRE(t.size() == 20);
  CHECK(t.t0() == Approx(-5e-6).epsilon(1e-12));
  CHECK(t.dt() == Approx(1e-6).epsilon(1e-12));
  REQUIRE(t.channels().size() == 1);
  CHECK(t.channel(0).name == "CH1");
  CHECK(t.channel(0).unit == "V");
  CHECK(t.channel(0).values.front() == -0.16);
  CHECK(t.channel(0).values.back() == 0.16);
  CHECK(t.channel(0).values[2] == 0.0);
  CHECK(t.source().vendor == "tektronix");
  CHECK(t.source().model == "TBS1052B");
  CHECK(t.source().file == scope_fixture("F0007CH1.CSV").string());
  // Trigger Point 5 is a sample index: -5 us + 5 * 1 us.
  REQUIRE(t.source().trigger_time_s.has_value());
  CHECK(*t.source().trigger_time_s == Approx(0.0).margin(1e-15));
}

TEST_CASE("Tektronix channel files of one shot are grouped whatever their case",
          "[read][tektronix]") {
  const auto shots = io::group_shots(
      {scope_fixture("f0007ch2.csv"), scope_fixture("rigol_sequence.csv"), scope_fixture("F0007CH1.CSV")});
  REQUIRE(shots.size() == 2);
  // In the order of first appearance: the Tektronix pair (first seen as CH2) before the Rigol file.
  REQUIRE(shots[0].size() == 2);
  CHECK(shots[0][0].filename() == "F0007CH1.CSV");
  CHECK(shots[0][1].filename() == "f0007ch2.csv");
  REQUIRE(shots[1].size() == 1);
  CHECK(shots[1][0].filename() == "rigol_sequence.csv");
}

TEST_CASE("Shots keep the order in which their files were given", "[read][tektronix]") {
  const auto shots = io::group_shots(
      {scope_fixture("rigol_sequence.csv"), scope_fixture("F0007CH1.CSV"), scope_fixture("f0007ch2.csv")});
  REQUIRE(shots.size() == 2);
  CHECK(shots[0][0].filename() == "rigol_sequence.csv");
  REQUIRE(shots[1].size() == 2);
  CHECK(shots[1][0].filename() == "F0007CH1.CSV");
}

TEST_CASE("A Tektronix shot merges CH1 and CH2 files on one time base", "[read][tektronix]") {
  io::ReadOptions options;
  options.min_channels = 2;
  const Trace t = io::read_shot({scope_fixture("F0007CH1.CSV"), scope_fixture("f0007ch2.csv")}, options);
  REQUIRE(t.channels().size() == 2);
  CHECK(t.channel(0).name == "CH1");
  CHECK(t.channel(1).name == "CH2");
  CHECK(t.channel("CH2").values.front() == 0.0);
  CHECK(t.channel("CH2").values.back() == 0.019);
  CHECK(t.size() == 20);
  CHECK(t.dt() == Approx(1e-6).epsilon(1e-12));
  CHECK(t.source().file == scope_fixture("F0007CH1.CSV").string());
  CHECK(t.source().model == "TBS1052B");
}

TEST_CASE("A Tektronix shot refuses files that do not belong together", "[read][tektronix]") {
  using Catch::Contains;
  const std::string ch1 = scope_fixture("F0007CH1.CSV").string();
  CHECK_THROWS_WITH(io::read_shot({scope_fixture("F0007CH1.CSV"), scope_fixture("rigol_time_column.csv")}),
                    Contains("rigol_time_column.csv: expected 20 samples like " + ch1) &&
                        Contains("found 5"));
  CHECK_THROWS_WITH(io::read_shot({scope_fixture("F0007CH1.CSV"), scope_fixture("F0007CH1.CSV")}),
                    Contains("expected a channel not already in the shot, found 'CH1' again"));
  io::ReadOptions two;
  two.min_channels = 2;
  // Alone, the CH1 file is one channel; the Source row (line 7) is what names it.
  CHECK_THROWS_WITH(io::read_shot({scope_fixture("F0007CH1.CSV")}, two),
                    Contains("F0007CH1.CSV:7:1: expected at least 2 channels, found 1 (CH1)"));
  CHECK_THROWS_AS(io::read_shot({}), std::invalid_argument);
}

TEST_CASE("Tektronix MSO file reads the TIME block with per-channel units", "[read][tektronix]") {
  const Trace t = io::read_scope_file(scope_fixture("tek_mso54_2ch.csv"));
  CHECK(io::detect_layout(text_of(scope_fixture("tek_mso54_2ch.csv"))) == "tektronix-mso");
  REQUIRE(t.size() == 10);
  CHECK(t.t0() == Approx(-8e-7).epsilon(1e-12));
  CHECK(t.dt() == Approx(2e-7).epsilon(1e-12)); // "Horizontal Units,S": seconds
  REQUIRE(t.channels().size() == 2);
  CHECK(t.channel(0).name == "CH1"); // the column names, not the user labels TX/RX
  CHECK(t.channel(1).name == "CH2");
  CHECK(t.channel(0).unit == "V");
  CHECK(t.channel(1).unit == "V");
  CHECK(t.channel(0).values.front() == 0.0);
  CHECK(t.channel(0).values.back() == 4.5);
  CHECK(t.channel(1).values.back() == -0.018);
  CHECK(t.source().vendor == "tektronix");
  CHECK(t.source().model == "MSO54");
  REQUIRE(t.source().trigger_time_s.has_value()); // Zero Index 4: -0.8 us + 4 * 0.2 us
  CHECK(*t.source().trigger_time_s == Approx(0.0).margin(1e-18));
}
