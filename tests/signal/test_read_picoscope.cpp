// PicoScope layouts: French locale (';', decimal comma) and English locale.
// Expected numbers are those make_fixtures.py writes.
#include <catch2/catch.hpp>

#include "test_data.hpp"

#include "benderlab/signal/io/scope_reader.hpp"

#include <filesystem>

namespace io = benderlab::signal::io;
using benderlab::signal::Trace;

using benderlab::test::scope_fixture;

TEST_CASE("PicoScope French-locale file: semicolons and decimal commas in us",
          "[read][picoscope]") {
  const Trace t = io::read_scope_file(scope_fixture("picoscope_fr.csv"));
  REQUIRE(t.size() == 8);
  CHECK(t.t0() == Approx(-10e-6).epsilon(1e-12)); // "(us)" converted to seconds
  CHECK(t.dt() == Approx(0.8e-6).epsilon(1e-9));
  REQUIRE(t.channels().size() == 2);
  CHECK(t.channel(0).name == "Channel A");
  CHECK(t.channel(1).name == "Channel B");
  CHECK(t.channel(0).unit == "V");
  CHECK(t.channel(1).unit == "mV"); // values stay in mV
  CHECK(t.channel(0).values.front() == -0.0003);
  CHECK(t.channel(0).values.back() == 3.4997);
  CHECK(t.channel(1).values.front() == 35.5);
  CHECK(t.channel(1).values.back() == 28.5);
  CHECK(t.source().vendor == "picoscope");
}

TEST_CASE("PicoScope English-locale file: commas and points in ms", "[read][picoscope]") {
  const Trace t = io::read_scope_file(scope_fixture("picoscope_en.csv"));
  REQUIRE(t.size() == 6);
  CHECK(t.t0() == Approx(-1e-3).epsilon(1e-12));
  CHECK(t.dt() == Approx(5e-5).epsilon(1e-9));
  CHECK(t.channel(0).unit == "mV");
  CHECK(t.channel(1).unit == "V");
  CHECK(t.channel(0).values.back() == 62.5);
  CHECK(t.channel(1).values.front() == -0.25);
  CHECK(io::detect_layout("Time,Channel A\n(ms),(V)\n\n0.0,1.0\n") == "picoscope");
}
