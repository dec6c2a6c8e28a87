// Generic CSV/TSV tables: what is guessed and how each option overrides the guess.
// Expected numbers are those make_fixtures.py writes.
#include <catch2/catch.hpp>

#include "test_data.hpp"

#include "benderlab/signal/io/scope_reader.hpp"

#include <filesystem>
#include <stdexcept>

namespace io = benderlab::signal::io;
using benderlab::signal::Trace;
using Catch::Contains;

using benderlab::test::scope_fixture;

TEST_CASE("Generic tab-separated table with NAME [UNIT] headers", "[read][generic]") {
  const Trace t = io::read_scope_file(scope_fixture("generic_tab_header.tsv"));
  REQUIRE(t.size() == 5);
  CHECK(t.t0() == 0.0);
  CHECK(t.dt() == Approx(1e-5).epsilon(1e-9)); // "time [ms]": 0.01 ms
  REQUIRE(t.channels().size() == 2);
  CHECK(t.channel(0).name == "TX");
  CHECK(t.channel(0).unit == "V");
  CHECK(t.channel(1).name == "RX");
  CHECK(t.channel(1).unit == "mV");
  CHECK(t.channel(1).values.back() == -6.0);
  CHECK(t.source().vendor == "generic");
}

TEST_CASE("Generic semicolon table with decimal commas and no header", "[read][generic]") {
  const Trace t = io::read_scope_file(scope_fixture("generic_semicolon_decimal_comma.csv"));
  REQUIRE(t.size() == 6);
  CHECK(t.dt() == Approx(1e-3).epsilon(1e-9));
  REQUIRE(t.channels().size() == 2);
  CHECK(t.channel(0).name == "CH1"); // no header: numbered
  CHECK(t.channel(0).unit.empty());
  CHECK(t.channel(0).values.front() == 1.5);
  CHECK(t.channel(1).values.back() == -11.25);
}

TEST_CASE("Generic whitespace-separated table", "[read][generic]") {
  const Trace t = io::read_scope_file(scope_fixture("generic_whitespace.txt"));
  REQUIRE(t.size() == 5);
  CHECK(t.dt() == Approx(1e-3).epsilon(1e-9));
  CHECK(t.channel(0).values.front() == -1.0);
  CHECK(t.channel(0).values.back() == 7.0);
}

TEST_CASE("Generic table with a units row under the names", "[read][generic]") {
  const Trace t = io::read_scope_file(scope_fixture("generic_units_row.csv"));
  REQUIRE(t.size() == 4);
  CHECK(t.dt() == Approx(0.5e-3).epsilon(1e-9)); // time unit "ms" from the units row
  CHECK(t.channel("TX").unit == "V");
  CHECK(t.channel("RX").unit == "mV");
  CHECK(t.channel("RX").values.back() == 30.0);
}

TEST_CASE("Generic single column needs dt and takes names and units from options",
          "[read][generic]") {
  CHECK_THROWS_WITH(io::read_scope_file(scope_fixture("generic_values_only.csv")),
                    Contains("generic_values_only.csv:1:1: expected a time column, or "
                             "options.dt_s for a table without one, found 1 column"));
  io::ReadOptions options;
  options.dt_s = 2e-6;
  options.channel_names = {"receiver"};
  options.channel_units = {"mV"};
  const Trace t = io::read_scope_file(scope_fixture("generic_values_only.csv"), options);
  REQUIRE(t.size() == 4);
  CHECK(t.t0() == 0.0);
  CHECK(t.dt() == 2e-6);
  CHECK(t.channel(0).name == "receiver");
  CHECK(t.channel(0).unit == "mV");
  CHECK(t.channel(0).values.back() == 0.125);
}

TEST_CASE("Generic options override every guess", "[read][generic]") {
  // No time column: all three columns are channels, the header names them.
  io::ReadOptions no_time;
  no_time.time_column = -1;
  no_time.dt_s = 1e-3;
  const Trace all = io::read_scope_file(scope_fixture("generic_units_row.csv"), no_time);
  REQUIRE(all.channels().size() == 3);
  CHECK(all.channel(0).name == "Time");
  CHECK(all.channel(0).unit == "ms");

  // Time in the last column, in microseconds, forced delimiter and decimal mark, no header.
  io::ReadOptions forced;
  forced.delimiter = ';';
  forced.decimal_mark = ',';
  forced.has_header = false;
  forced.time_column = 1;
  forced.time_unit = "us";
  const Trace t = io::read_scope_text("5,0;0,0\n6,0;0,5\n7,0;1,0\n", "forced.csv", forced);
  CHECK(t.dt() == Approx(0.5e-6).epsilon(1e-12));
  CHECK(t.channel(0).values.back() == 7.0);

  // A header row read as data when the caller says there is none.
  io::ReadOptions headerless;
  headerless.has_header = false;
  CHECK_THROWS_WITH(io::read_scope_text("t,a\n0,1\n1,2\n", "h.csv", headerless),
                    Contains("h.csv:1:1: expected a number with '.' as decimal mark in field 1 "
                             "(time), found 't'"));
}

TEST_CASE("Generic options that contradict each other are refused", "[read][generic]") {
  io::ReadOptions both;
  both.time_column = 0;
  both.dt_s = 1e-3;
  CHECK_THROWS_AS(io::read_scope_text("0,1\n1,2\n", "x.csv", both), std::invalid_argument);
  io::ReadOptions vendor_and_generic;
  vendor_and_generic.vendor = "keysight";
  vendor_and_generic.dt_s = 1e-3;
  CHECK_THROWS_AS(io::read_scope_text("0,1\n1,2\n", "x.csv", vendor_and_generic),
                  std::invalid_argument);
  io::ReadOptions unknown;
  unknown.vendor = "lecroy";
  CHECK_THROWS_WITH(io::read_scope_text("0,1\n1,2\n", "x.csv", unknown),
                    Contains("unknown vendor 'lecroy'"));
  io::ReadOptions same_marks;
  same_marks.delimiter = ',';
  same_marks.decimal_mark = ',';
  CHECK_THROWS_AS(io::read_scope_text("0,1\n1,2\n", "x.csv", same_marks), std::invalid_argument);
}

TEST_CASE("A forced vendor reads a file the detector would call generic", "[read][generic]") {
  // Two lines of a Siglent file without the Source row: no key the detector needs.
  const std::string text = "Second,Volt\n0.0,1.0\n1.0e-9,2.0\n";
  CHECK(io::detect_layout(text) == "generic");
  io::ReadOptions siglent;
  siglent.vendor = "siglent";
  // The siglent parser looks for its units row below line 1, so it says what it missed.
  CHECK_THROWS_WITH(io::read_scope_text(text, "s.csv", siglent),
                    Contains("s.csv:1:1: expected a 'Second,Volt' row over the data"));
  siglent.vendor = "generic";
  const Trace t = io::read_scope_text(text, "s.csv", siglent);
  CHECK(t.channel(0).name == "Volt");
}

TEST_CASE("Units are respelled but never dropped", "[read][generic]") {
  const Trace t = io::read_scope_text("time [\xC2\xB5s],a (Volts),b [\xCE\xBCV],c [MV],d [mA],e [N]\n"
                                      "0,1,1,1,1,1\n2,1,1,1,1,1\n",
                                      "units.csv");
  CHECK(t.dt() == Approx(2e-6).epsilon(1e-12)); // micro sign U+00B5
  CHECK(t.channel("a").unit == "V");
  CHECK(t.channel("b").unit == "uV"); // Greek mu U+03BC
  CHECK(t.channel("c").unit == "MV"); // not a known unit: kept as written
  CHECK(t.channel("d").unit == "mA");
  CHECK(t.channel("e").unit == "N");
}

TEST_CASE("A file that is not UTF-8 is read as Latin-1: a Windows export's micro sign", "[read][generic]") {
  // 0xB5 alone (Latin-1 / Windows-1252 "µ") is no UTF-8; as Latin-1 it is U+00B5, the micro sign.
  const Trace t = io::read_scope_text("Time (\xB5s),Probe \xE9\xE9 (V)\n0,1\n2,1\n", "latin1.csv");
  CHECK(t.dt() == Approx(2e-6).epsilon(1e-12));
  CHECK(t.channels().back().name == "Probe \xC3\xA9\xC3\xA9"); // the Latin-1 e-acute, in UTF-8
}

TEST_CASE("Lines ended by CR alone (classic Mac OS exports) are read as lines", "[read][generic]") {
  const Trace t = io::read_scope_text("time_s,a,b\r0,1,0\r1,0,0\r2,0,1\r", "cr.csv");
  CHECK(t.size() == 3);
  CHECK(t.dt() == Approx(1.0));
  CHECK(t.channel("b").values == std::vector<double>{0.0, 0.0, 1.0});
  CHECK(io::detect_layout("time_s,a,b\r0,1,0\r1,0,0\r") == io::detect_layout("time_s,a,b\n0,1,0\n1,0,0\n"));
}

TEST_CASE("A time unit the file does not state is an assumption the trace carries", "[read][generic]") {
  // A PicoScope export without its header lines is in ms; read as s it is 1000x off, so say so.
  const Trace bare = io::read_scope_text("0,1,0\n0.5,0,1\n1,0,0\n", "bare.csv");
  CHECK(bare.source().assumptions == std::vector<std::string>{"time_unit_assumed_s"});
  CHECK(io::read_scope_text("time [ms],a\n0,1\n1,0\n", "stated.csv").source().assumptions.empty());
  io::ReadOptions given;
  given.time_unit = "ms";
  CHECK(io::read_scope_text("0,1,0\n0.5,0,1\n1,0,0\n", "given.csv", given).source().assumptions.empty());
}

TEST_CASE("UTF-16 text with a byte-order mark is read, both byte orders", "[read][generic]") {
  // "Time (µs),CH1 (V)\n0,1\n2,0\n" as Windows writes "Unicode" text.
  const std::u16string text = u"Time (\u00B5s),CH1 (V)\n0,1\n2,0\n";
  for (const bool little : {true, false}) {
    std::string bytes = little ? "\xFF\xFE" : "\xFE\xFF";
    for (const char16_t c : text) {
      const char low = static_cast<char>(c & 0xFF), high = static_cast<char>(c >> 8);
      bytes += little ? std::string{low, high} : std::string{high, low};
    }
    INFO((little ? "little" : "big") << "-endian");
    const Trace t = io::read_scope_text(bytes, "utf16.csv");
    CHECK(t.dt() == Approx(2e-6).epsilon(1e-12));
    CHECK(t.channel("CH1").values == std::vector<double>{1.0, 0.0});
  }
}

TEST_CASE("A first row with a missing-value mark among numbers is data, refused where it stands", "[read][generic]") {
  // As a "header" it silently took the first samples with it.
  CHECK_THROWS_WITH(io::read_scope_text("#N/A,1,0\n1,0,0\n2,0,1\n", "na.csv"),
                    Catch::Contains("na.csv:1:1:") && Catch::Contains("found '#N/A'"));
}
