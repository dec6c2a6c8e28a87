// write_trace_csv -> read_scope_file gives the same trace back.
#include <catch2/catch.hpp>

#include "benderlab/signal/io/scope_reader.hpp"
#include "benderlab/signal/io/trace_csv_writer.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace io = benderlab::signal::io;
namespace fs = std::filesystem;
using benderlab::signal::Channel;
using benderlab::signal::Trace;

namespace {

// A fresh folder for one test, removed at the end.
struct ScratchFolder {
  explicit ScratchFolder(const std::string& name)
      : path(fs::temp_directory_path() / ("benderlab_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  fs::path path;
};

} // namespace

TEST_CASE("write_trace_csv output reads back to the same trace", "[read][writer]") {
  const ScratchFolder folder("roundtrip_test");
  // Values with long decimal expansions, extremes and a negative zero.
  std::vector<double> a;
  std::vector<double> b;
  for (int i = 0; i < 257; ++i) {
    a.push_back(std::sin(0.1 * i) / 3.0);
    b.push_back(i % 7 == 0 ? 1e-300 * i : -1.0 / (i + 1.0));
  }
  b[1] = -0.0;
  const double dt = 1.0 / 3.0 * 1e-6; // not a short decimal
  const Trace original(-1.25e-3 / 7.0, dt, {{"TX", "V", a}, {"RX top", "mV", b}});
  const fs::path out = folder.path / "trace.csv";
  io::write_trace_csv(original, out);
  CHECK_FALSE(fs::exists(folder.path / "trace.csv.partial"));

  const Trace back = io::read_scope_file(out);
  CHECK(io::detect_layout("time_s,TX [V]\n0,1\n") == "generic");
  REQUIRE(back.size() == original.size());
  CHECK(back.t0() == original.t0());
  CHECK(back.dt() == Approx(dt).epsilon(1e-12));
  REQUIRE(back.channels().size() == 2);
  for (std::size_t c = 0; c < 2; ++c) {
    CHECK(back.channel(c).name == original.channel(c).name);
    CHECK(back.channel(c).unit == original.channel(c).unit);
    CHECK(back.channel(c).values == original.channel(c).values); // bit for bit
  }
  CHECK(std::signbit(back.channel(1).values[1]));
}

TEST_CASE("write_trace_csv refuses names a cell cannot hold and leaves no half file",
          "[read][writer]") {
  const ScratchFolder folder("writer_refusals_test");
  const Trace comma(0.0, 1.0, {{"a,b", "V", {1.0, 2.0}}});
  CHECK_THROWS_AS(io::write_trace_csv(comma, folder.path / "x.csv"), std::invalid_argument);
  const Trace bracket(0.0, 1.0, {{"a", "[V]", {1.0, 2.0}}});
  CHECK_THROWS_AS(io::write_trace_csv(bracket, folder.path / "x.csv"), std::invalid_argument);
  CHECK_FALSE(fs::exists(folder.path / "x.csv"));

  const Trace fine(0.0, 1.0, {{"a", "V", {1.0, 2.0}}});
  CHECK_THROWS_WITH(io::write_trace_csv(fine, folder.path / "missing" / "x.csv"),
                    Catch::Contains("cannot write"));
  CHECK_FALSE(fs::exists(folder.path / "missing"));
}
