// Bad input: every case must be a ReadError whose message names file, line and column, what was
// expected and what was found. Positions are counted by hand from the fixtures (make_fixtures.py).
#include <catch2/catch.hpp>

#include "test_data.hpp"

#include "benderlab/signal/io/scope_reader.hpp"

#include <filesystem>
#include <string>

namespace io = benderlab::signal::io;
using Catch::Contains;

namespace {

std::string fixture(const char* name) { return benderlab::test::scope_fixture(name).string(); }

// The ReadError message of reading `name`, or "" when it reads.
std::string read_error(const char* name, const io::ReadOptions& options = {}) {
  try {
    io::read_scope_file(fixture(name), options);
  } catch (const io::ReadError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST_CASE("Empty and header-only files say what is missing", "[read][errors]") {
  CHECK_THAT(read_error("bad_empty.csv"),
             Contains(fixture("bad_empty.csv") +
                      ":1:1: expected a scope header or data, found an empty file"));
  CHECK_THROWS_WITH(
      io::read_scope_text("\r\n  \r\n", "blank.csv"),
      Contains("blank.csv:1:1: expected a scope header or data, found an empty file"));
  CHECK_THAT(read_error("bad_header_only.csv"),
             Contains("bad_header_only.csv:3:1: expected data rows after the header, found the end "
                      "of the file"));
  CHECK_THROWS_WITH(io::read_scope_text("time_s,a\n0,1\n", "one.csv"),
                    Contains("one.csv:3:1: expected at least 2 data rows to derive the sample "
                             "interval, found 1 row"));
}

TEST_CASE("Cells that are no finite number are located", "[read][errors]") {
  CHECK_THAT(read_error("bad_non_numeric.csv"),
             Contains("bad_non_numeric.csv:5:19: expected a number with '.' as decimal mark in "
                      "field 3 (channel '2'), found 'oops'"));
  CHECK_THAT(
      read_error("bad_nan.csv"),
      Contains("bad_nan.csv:3:9: expected a finite number in field 3 (channel 'b'), found 'nan'"));
  CHECK_THAT(read_error("bad_inf_picoscope.csv"),
             Contains("bad_inf_picoscope.csv:5:7: expected a finite number in field 2 (channel "
                      "'Channel A'), found '\xE2\x88\x9E' (an over-range sample)"));
  CHECK_THAT(
      read_error("bad_decimal_comma.csv"),
      Contains("bad_decimal_comma.csv:12:7: expected a number with '.' as decimal mark in "
               "field 2 (channel 'ch'), found '0,25' (a decimal comma: set decimal_mark to ',')"));
  CHECK_THAT(read_error("bad_time_unit.csv"),
             Contains("bad_time_unit.csv:2:1: expected a time unit (s, ms, us, ns, ps, second), "
                      "found '(min)'"));
}

TEST_CASE("Missing cells and holes in the rows are located", "[read][errors]") {
  CHECK_THAT(read_error("bad_missing_cell.csv"),
             Contains("bad_missing_cell.csv:4:10: expected a number in field 3 (channel 'CH2'), "
                      "found the end of the line"));
  CHECK_THAT(read_error("bad_keysight_hole.csv"),
             Contains("bad_keysight_hole.csv:4:19: expected a number in field 3 (channel '2') "
                      "(only the last rows may be incomplete), found an empty cell"));
  CHECK_THAT(read_error("bad_blank_line.csv"),
             Contains("bad_blank_line.csv:4:1: expected a data row (blank lines only after the "
                      "last row), found an empty line"));
  CHECK_THAT(read_error("bad_record_length.CSV"),
             Contains("bad_record_length.CSV:1:15: expected 20 data rows as the record length "
                      "says, found 19 rows"));
}

TEST_CASE("Times that do not advance uniformly are located", "[read][errors]") {
  CHECK_THAT(read_error("bad_non_monotonic.csv"),
             Contains("bad_non_monotonic.csv:4:1: expected a time after the previous row's 0.001 "
                      "s, found '0.001'"));
  // 0.002 -> 0.004: a row is missing; the typical step is 1 ms.
  CHECK_THAT(read_error("bad_non_uniform.csv"),
             Contains("bad_non_uniform.csv:5:1: expected a time step of 0.001 s (within 30 %), "
                      "found '0.004', 0.002 s after the previous row"));
  CHECK_THAT(read_error("bad_sequence_gap.csv"),
             Contains("bad_sequence_gap.csv:5:1: expected sample number 2 (numbers count up by "
                      "one), found '3'"));
  // Printed times rounded to a tenth of dt are still uniform.
  CHECK_NOTHROW(io::read_scope_text("time_s,a\n0.00,1\n0.11,1\n0.19,1\n0.31,1\n0.40,1\n", "r.csv"));
}

TEST_CASE("Too few channels for the caller is a located error", "[read][errors]") {
  io::ReadOptions two;
  two.min_channels = 2;
  CHECK_THAT(read_error("siglent_2line.csv", two),
             Contains("siglent_2line.csv:1:1: expected at least 2 channels, found 1 (CH2)"));
  io::ReadOptions three_names;
  three_names.channel_names = {"a", "b", "c"};
  CHECK_THAT(
      read_error("picoscope_en.csv", three_names),
      Contains(
          "picoscope_en.csv:1:1: expected as many options.channel_names as channels (2), found 3"));
}

TEST_CASE("Files above the size limit are refused before reading", "[read][errors]") {
  io::ReadOptions gib;
  gib.max_file_bytes = 1u << 20;
  // A size limit is reported exactly and readably; the text is not looked at.
  CHECK_THROWS_WITH(io::read_scope_text(std::string((1u << 20) + 1, 'x'), "huge.csv", gib),
                    Contains("huge.csv: expected a file of at most 1048576 bytes (1.00 MiB) "
                             "(ReadOptions::max_file_bytes), found 1048577 bytes (1.00 MiB)"));
  io::ReadOptions small;
  small.max_file_bytes = 100;
  CHECK_THAT(read_error("F0007CH1.CSV", small),
             Contains("F0007CH1.CSV: expected a file of at most 100 bytes") &&
                 Contains("found 972 bytes"));
  CHECK_THROWS_WITH(io::read_scope_text(std::string(101, '1'), "big.csv", small),
                    Contains("big.csv: expected a file of at most 100 bytes") &&
                        Contains("found 101 bytes"));
}

TEST_CASE("ReadError carries the position and a missing file is a ReadError", "[read][errors]") {
  try {
    io::read_scope_file(fixture("bad_nan.csv"));
    FAIL("bad_nan.csv was read");
  } catch (const io::ReadError& e) {
    CHECK(e.file() == fixture("bad_nan.csv"));
    CHECK(e.line() == 3);
    CHECK(e.column() == 9);
    CHECK(e.found() == "'nan'");
  }
  CHECK_THAT(read_error("no_such_file.csv"),
             Contains("no_such_file.csv: expected a readable file, found "));
}

TEST_CASE("File text in a message has its control bytes escaped and is cut", "[read][errors]") {
  // An ESC sequence in a cell would clear the terminal that prints the message.
  CHECK_THROWS_WITH(io::read_scope_text("time_s,a\n0,1\n1,\x1B[2J\n", "esc.csv"),
                    Contains("found '\\x1B[2J'"));
  // A cut falls between characters: 39 bytes and a two-byte micro sign are not split at 40.
  CHECK_THROWS_WITH(io::read_scope_text("time_s,a\n0,1\n1," + std::string(39, 'x') + "\xC2\xB5\xC2\xB5\n", "cut.csv"),
                    Contains("found '" + std::string(39, 'x') + "...'"));
  const std::string long_cell(100000, 'x');
  for (const std::string& text : {"time_s,a\n0,1\n1," + long_cell + "\n", "Time (" + long_cell + "),a\n0,1\n1,1\n"}) {
    try {
      io::read_scope_text(text, "long.csv");
      FAIL("read a cell of x");
    } catch (const io::ReadError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).size() < 400);
    }
  }
}

TEST_CASE("A table wider than max_channels is refused before its rows are read", "[read][errors]") {
  // A row of a million cells cost 1.3 GB of per-channel bookkeeping for a 4 MB file.
  std::string cells;
  for (int k = 0; k < 5000; ++k) cells += ",1";
  const std::string table = "0" + cells + "\n1" + cells + "\n"; // time 0, 1 s and 5000 channels
  CHECK_THROWS_WITH(io::read_scope_text(table, "wide.csv"),
                    Contains("wide.csv:1:1: expected at most 4096 channels, found 5000"));
  io::ReadOptions wider;
  wider.max_channels = 5000;
  CHECK(io::read_scope_text(table, "wide.csv", wider).channels().size() == 5000);
}
