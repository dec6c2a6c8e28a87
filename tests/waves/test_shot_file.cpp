// A virtual shot written to HDF5 reads back with every channel, its unit and the distances.
#include <catch2/catch.hpp>

#include "lattice_scenes.hpp"
#include "scratch_folder.hpp"

#include "benderlab/dem/series_file.hpp"
#include "benderlab/waves/shot_file.hpp"

#include <fstream>

using namespace benderlab;
using namespace benderlab::waves;

TEST_CASE("a virtual shot round-trips through its HDF5 file", "[shot_file]") {
  const Lattice lattice = build_lattice(test::clay_lattice(LatticeKind::square, 24));
  BenderTestSettings t;
  t.pulse.frequency_hz = 2e7;
  t.pulse.amplitude_m = 1e-13;
  t.transmitter = lattice.rows.front();
  t.receivers = test::row_receivers(lattice, {8, 16});
  t.force_wall = 0;
  t.duration_s = 5e-8;
  const VirtualShot shot = run_bender_test(lattice.state, {}, t);
  const ScratchFolder scratch("shot_file");
  write_shot_file(shot, scratch / "shot.h5");
  const dem::SeriesFile back = dem::read_series_file(scratch / "shot.h5");
  CHECK(back.kind == "virtual bender shot");
  REQUIRE(back.series.size() == shot.trace.channels().size() + 2);
  CHECK(back.series.front().name == "time");
  CHECK(back.series.front().values.back() == shot.trace.time(shot.trace.size() - 1));
  for (std::size_t c = 0; c < shot.trace.channels().size(); ++c) {
    CHECK(back.series[c + 1].name == shot.trace.channel(c).name);
    CHECK(back.series[c + 1].unit == shot.trace.channel(c).unit);
    CHECK(back.series[c + 1].values == shot.trace.channel(c).values);
  }
  CHECK(back.series.back().values == shot.receiver_distance_m);
  CHECK(back.scalars.at(2).values.at(0) == shot.peak_shear_strain);
}

TEST_CASE("reading a file that is not a series file names it", "[shot_file]") {
  const ScratchFolder scratch("shot_file_bad");
  { std::ofstream(scratch / "text.h5") << "not hdf5\n"; }
  CHECK_THROWS_WITH(dem::read_series_file(scratch / "text.h5"), Catch::Contains("text.h5"));
  dem::SeriesFile bad;
  bad.scalars.push_back({"two", "s", {1.0, 2.0}});
  CHECK_THROWS_WITH(dem::write_series_file(scratch / "bad.h5", bad), Catch::Contains("not 1"));
  CHECK_FALSE(std::filesystem::exists(scratch / "bad.h5"));
}
