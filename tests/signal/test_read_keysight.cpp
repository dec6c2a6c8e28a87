// Keysight/Agilent InfiniiVision layout. Expected numbers are those make_fixtures.py writes.
#include <catch2/catch.hpp>

#include "test_data.hpp"

#include "benderlab/signal/io/scope_reader.hpp"

#include <filesystem>

namespace io = benderlab::signal::io;
using benderlab::signal::Trace;

using benderlab::test::scope_fixture;

TEST_CASE("Keysight file reads analog channels and skips the bus column", "[read][keysight]") {
  const Trace t = io::read_scope_file(scope_fixture("keysight_2ch_bus.csv"));
  // Ten rows, the last two with CH2 empty: a shorter record, cut off.
  REQUIRE(t.size() == 8);
  CHECK(t.t0() == Approx(-2e-6).epsilon(1e-12));
  CHECK(t.dt() == Approx(1e-8).epsilon(1e-9));
  REQUIRE(t.channels().size() == 2); // BUS1 (hex words) is not a channel
  CHECK(t.channel(0).name == "1");
  CHECK(t.channel(1).name == "2");
  CHECK(t.channel(0).unit == "V");
  CHECK(t.channel(1).unit == "V");
  CHECK(t.channel(0).values.front() == 1e-3); // "+1.00000E-03"
  CHECK(t.channel(0).values.back() == 8e-3);
  CHECK(t.channel(1).values.front() == -402.01005e-6);
  CHECK(t.channel(1).values[1] == 0.0);     // "+0.0E+00"
  CHECK(t.channel(1).values.back() == 0.0); // "-0.0E+00"
  CHECK(t.source().vendor == "keysight");
  CHECK(t.source().model.empty());
  CHECK_FALSE(t.source().trigger_time_s.has_value());
}

TEST_CASE("Keysight layout is recognised by its x-axis header", "[read][keysight]") {
  CHECK(io::detect_layout("x-axis,1,2\nsecond,Volt,Volt\n+0.0E+00,+1.0E+00,+2.0E+00\n") ==
        "keysight-infiniivision");
  const Trace t = io::read_scope_text("x-axis,1\r\nsecond,Volt\r\n-1.0E-09,+1.0E+00\r\n"
                                      "+0.0E+00,+2.0E+00\r\n+1.0E-09,+3.0E+00\r\n",
                                      "memory.csv");
  CHECK(t.size() == 3);
  CHECK(t.dt() == Approx(1e-9).epsilon(1e-12));
  CHECK(t.channel("1").values.back() == 3.0);
}
