// Rigol layouts: sample numbers with Start/Increment, no X column, and times in the X column.
// Expected numbers are those make_fixtures.py writes.
#include <catch2/catch.hpp>

#include "test_data.hpp"

#include "benderlab/signal/io/scope_reader.hpp"

#include <filesystem>

namespace io = benderlab::signal::io;
using benderlab::signal::Trace;

using benderlab::test::scope_fixture;

TEST_CASE("Rigol file rebuilds time from Start and Increment", "[read][rigol]") {
  const Trace t = io::read_scope_file(scope_fixture("rigol_sequence.csv"));
  REQUIRE(t.size() == 12);
  CHECK(t.t0() == -1e-6); // copied from the header, not fitted
  CHECK(t.dt() == 5e-8);
  REQUIRE(t.channels().size() == 2);
  CHECK(t.channel(0).name == "CH1");
  CHECK(t.channel(1).name == "CH2");
  CHECK(t.channel(0).unit == "V");
  CHECK(t.channel(0).values.front() == 0.0);
  CHECK(t.channel(0).values.back() == 2.75);
  CHECK(t.channel(1).values.front() == -0.5);
  CHECK(t.channel(1).values.back() == 0.6);
  CHECK(t.source().vendor == "rigol");
}

TEST_CASE("Rigol file without a sequence column", "[read][rigol]") {
  const Trace t = io::read_scope_file(scope_fixture("rigol_no_sequence.csv"));
  REQUIRE(t.size() == 6);
  CHECK(t.t0() == -2e-3);
  CHECK(t.dt() == 1e-5);
  REQUIRE(t.channels().size() == 1);
  CHECK(t.channel(0).name == "CH1");
  CHECK(t.channel(0).values.front() == 1.2);
  CHECK(t.channel(0).values.back() == 0.2);
}

TEST_CASE("Rigol file with times in the X column", "[read][rigol]") {
  const Trace t = io::read_scope_file(scope_fixture("rigol_time_column.csv"));
  REQUIRE(t.size() == 5);
  CHECK(t.t0() == -1e-6);
  CHECK(t.dt() == Approx(1e-7).epsilon(1e-9));
  CHECK(t.channel(0).name == "CH1");
  CHECK(t.channel(0).values.back() == 0.04);
  CHECK(io::detect_layout("X,CH1,\nSecond,Volt,\n0.0,1.0,\n") == "rigol");
}
