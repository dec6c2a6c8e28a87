// The real scope exports in /work/shared/data/scope-samples (never copied into the repository).
// Expected numbers were read from the files with Python's csv module, independently of these
// readers (row counts and dt also match the folder's README.md). Skips when the folder is absent.
#include <catch2/catch.hpp>

#include "benderlab/signal/io/scope_reader.hpp"
#include "benderlab/signal/io/shot.hpp"

#include <filesystem>

namespace io = benderlab::signal::io;
namespace fs = std::filesystem;
using benderlab::signal::Trace;

namespace {

const fs::path samples = fs::path(BENDERLAB_SHARED_DATA_DIR) / "scope-samples";

bool have_samples() {
  if (fs::is_directory(samples)) return true;
  WARN("shared scope samples not found at " << samples.string() << ": skipped");
  return false;
}

} // namespace

TEST_CASE("Real Tektronix TDS2024B files pair into one two-channel shot", "[read][shared]") {
  if (!have_samples()) return;
  const auto shots = io::group_shots(
      {samples / "tektronix_tds2024b_F0002CH2.CSV", samples / "tektronix_tds2024b_F0002CH1.CSV"});
  REQUIRE(shots.size() == 1);
  io::ReadOptions two;
  two.min_channels = 2;
  const Trace t = io::read_shot(shots.front(), two);
  REQUIRE(t.size() == 2500);
  CHECK(t.t0() == Approx(-0.0193).epsilon(1e-12));
  CHECK(t.dt() == Approx(2e-5).epsilon(1e-9));
  CHECK(t.channel(0).name == "CH1");
  CHECK(t.channel(1).name == "CH2");
  CHECK(t.channel(0).unit == "V");
  CHECK(t.channel(0).values.front() == 0.72);
  CHECK(t.channel(0).values.back() == 0.8);
  CHECK(t.channel(1).values.front() == 0.688);
  CHECK(t.channel(1).values.back() == 0.792);
  CHECK(t.source().model == "TDS2024B");
  REQUIRE(t.source().trigger_time_s.has_value()); // Trigger Point 965: -0.0193 + 965 * 2e-5
  CHECK(*t.source().trigger_time_s == Approx(0.0).margin(1e-12));
}

TEST_CASE("Real Keysight InfiniiVision export", "[read][shared]") {
  if (!have_samples()) return;
  const Trace t = io::read_scope_file(samples / "keysight_infiniivision_2ch_scope_0.csv");
  REQUIRE(t.size() == 2000);
  CHECK(t.t0() == -1e-6);
  CHECK(t.dt() == Approx(1e-9).epsilon(1e-9));
  CHECK(t.channel(0).name == "1");
  CHECK(t.channel(1).name == "2");
  CHECK(t.channel(0).unit == "V");
  CHECK(t.channel(0).values.front() == -402.01005e-6);
  CHECK(t.channel(0).values.back() == -201.00502e-6);
  CHECK(t.channel(1).values.front() == -201.00502e-6);
  CHECK(t.channel(1).values.back() == -201.00502e-6);
  CHECK(t.source().vendor == "keysight");
}

TEST_CASE("Real Rigol DS1000Z export", "[read][shared]") {
  if (!have_samples()) return;
  const Trace t = io::read_scope_file(samples / "rigol_ds1000z_2ch_NewFile1.csv");
  REQUIRE(t.size() == 3000);
  CHECK(t.t0() == -2.6e-6);
  CHECK(t.dt() == 2e-9);
  CHECK(t.channel(0).name == "CH1");
  CHECK(t.channel(1).unit == "V");
  CHECK(t.channel(0).values.front() == 0.276);
  CHECK(t.channel(0).values.back() == -0.012);
  CHECK(t.channel(1).values.front() == 0.4);
  CHECK(t.channel(1).values.back() == 27.2);
  CHECK(t.source().vendor == "rigol");
}

TEST_CASE("Real Siglent SDS two-line export", "[read][shared]") {
  if (!have_samples()) return;
  const Trace t = io::read_scope_file(samples / "siglent_sds_2lineheader_SDS00001.csv");
  REQUIRE(t.size() == 700);
  CHECK(t.t0() == Approx(-3.5e-7).epsilon(1e-12));
  CHECK(t.dt() == Approx(1e-9).epsilon(1e-9));
  REQUIRE(t.channels().size() == 1);
  CHECK(t.channel(0).name == "CH1");
  CHECK(t.channel(0).unit == "V");
  CHECK(t.channel(0).values.front() == -15.136);
  CHECK(t.channel(0).values.back() == 16.192);
  CHECK(t.source().vendor == "siglent");
}

TEST_CASE("Real PicoScope French-locale export", "[read][shared]") {
  if (!have_samples()) return;
  const Trace t = io::read_scope_file(samples / "picoscope_frlocale_semicolon_2ch_V_mV.csv");
  REQUIRE(t.size() == 2445);
  CHECK(t.t0() == Approx(-8.03053938e-3).epsilon(1e-12));
  // (92.07570001 - -8.03053938) ms / 2444 = 0.0409599997504 ms: the printed times drift a little.
  CHECK(t.dt() == Approx(0.04096e-3).epsilon(1e-7));
  CHECK(t.channel(0).name == "Channel A");
  CHECK(t.channel(1).name == "Channel B");
  CHECK(t.channel(0).unit == "V");
  CHECK(t.channel(1).unit == "mV");
  CHECK(t.channel(0).values.front() == -0.00030519);
  CHECK(t.channel(0).values.back() == 4.953764);
  CHECK(t.channel(1).values.front() == 35.56627);
  CHECK(t.channel(1).values.back() == 34.21735);
  CHECK(t.source().vendor == "picoscope");
}
