// Siglent layouts: the two-line header and the full header with its unit rule.
// Expected numbers are those make_fixtures.py writes.
#include <catch2/catch.hpp>

#include "test_data.hpp"

#include "benderlab/signal/io/scope_reader.hpp"

#include <filesystem>

namespace io = benderlab::signal::io;
using benderlab::signal::Trace;

using benderlab::test::scope_fixture;

TEST_CASE("Siglent two-line file with a byte-order mark and CRLF", "[read][siglent]") {
  const Trace t = io::read_scope_file(scope_fixture("siglent_2line.csv"));
  REQUIRE(t.size() == 6);
  CHECK(t.t0() == Approx(-5e-7).epsilon(1e-12));
  CHECK(t.dt() == Approx(1e-7).epsilon(1e-9));
  REQUIRE(t.channels().size() == 1);
  CHECK(t.channel(0).name == "CH2");          // from "Source,CH2"
  CHECK(t.channel(0).unit == "V");            // "Volt"
  CHECK(t.channel(0).values.front() == 1.25); // "+1.250000E+00"
  CHECK(t.channel(0).values.back() == -1.25);
  CHECK(t.source().vendor == "siglent");
  CHECK(t.source().model.empty());
}

TEST_CASE("Siglent full header: the data's unit row wins over the unit stamp", "[read][siglent]") {
  const Trace t = io::read_scope_file(scope_fixture("siglent_full_header.csv"));
  REQUIRE(t.size() == 6);
  CHECK(t.t0() == Approx(-3e-6).epsilon(1e-12));
  CHECK(t.dt() == Approx(1e-6).epsilon(1e-9));
  REQUIRE(t.channels().size() == 2);
  CHECK(t.channel(0).name == "CH1"); // from the "CH1:" stamps
  CHECK(t.channel(1).name == "CH2");
  CHECK(t.channel(0).unit == "V"); // unit row says Volt, stamp says mV: the row wins
  CHECK(t.channel(1).unit == "V"); // unit row says Value (no unit): the stamp CH2:V is used
  CHECK(t.channel(0).values.back() == 0.06);
  CHECK(t.channel(1).values.front() == 0.5);
  CHECK(t.channel(1).values.back() == -0.75);
  CHECK(t.source().model == "SDS1104X-E");
}
