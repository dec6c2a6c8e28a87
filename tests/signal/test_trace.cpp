#include <catch2/catch.hpp>

#include "benderlab/signal/trace.hpp"

#include <stdexcept>

using benderlab::signal::Channel;
using benderlab::signal::Trace;

TEST_CASE("Trace keeps a uniform time base and named channels", "[trace]") {
  const Trace t(-1e-3, 2e-6, {{"CH1", "V", {0.0, 1.0, 2.0}}, {"CH2", "mV", {3.0, 4.0, 5.0}}});
  CHECK(t.size() == 3);
  CHECK(t.time(2) == Approx(-1e-3 + 4e-6));
  CHECK(t.sampling_rate_hz() == Approx(5e5));
  CHECK(t.channel("CH2").unit == "mV");
  CHECK(t.channel(1).values[2] == 5.0);
}

TEST_CASE("Trace refuses inconsistent input with a message naming it", "[trace]") {
  CHECK_THROWS_WITH(Trace(0.0, 0.0, {{"a", "V", {1.0}}}), Catch::Contains("dt"));
  CHECK_THROWS_WITH(Trace(0.0, 1.0, {{"a", "V", {1.0}}, {"b", "V", {1.0, 2.0}}}),
                    Catch::Contains("'b' has 2 samples"));
  const Trace t(0.0, 1.0, {{"in", "V", {1.0}}});
  CHECK_THROWS_WITH(t.channel("out"), Catch::Contains("no channel named 'out'") &&
                                          Catch::Contains("in"));
}

TEST_CASE("Trace operations return new traces and leave the original alone", "[trace]") {
  const Trace t(0.0, 1.0, {{"in", "V", {1.0, 2.0}}, {"out", "V", {3.0, 4.0}}});
  const Trace only_out = t.select({"out"});
  CHECK(only_out.channels().size() == 1);
  CHECK(only_out.channel(0).name == "out");
  CHECK(t.channels().size() == 2);
  const Trace shifted = t.with_time_base(5.0, 0.5);
  CHECK(shifted.time(1) == 5.5);
  CHECK(t.time(1) == 1.0);
}

TEST_CASE("samples before a time count exactly, also on a sample", "[trace]") {
  const Trace t(-1e-3, 1e-4, {{"a", "V", std::vector<double>(20, 0.0)}});
  CHECK(t.samples_before(-2e-3) == 0);
  CHECK(t.samples_before(-1e-3) == 0);  // the first sample is not before itself
  CHECK(t.samples_before(0.0) == 10);   // t = 0 is sample 10 (t0 + 10 dt)
  CHECK(t.samples_before(1e-9) == 11);
  CHECK(t.samples_before(1.0) == 20);
  for (std::size_t i = 0; i < 20; ++i) CHECK(t.samples_before(t.time(i)) == i);
}
