#include <catch2/catch.hpp>

#include "benderlab/signal/cross_correlation.hpp"
#include "test_pick_shots.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <string>

using namespace benderlab::signal;
using namespace benderlab::signal::test;

namespace {

// Sections '# <name> <count>' followed by one number per line, as written by
// tests/data/scipy/generate_correlate_reference.py.
std::map<std::string, std::vector<double>> read_reference(const std::string& name) {
  const std::string path =
      std::string(BENDERLAB_TEST_DATA_DIR) + "/scipy/correlate_" + name + ".txt";
  std::ifstream in(path);
  REQUIRE(in.good());
  std::map<std::string, std::vector<double>> sections;
  std::vector<double>* current = nullptr;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto name_start = line.find_first_not_of("# ");
      current = &sections[line.substr(name_start, line.find(' ', name_start) - name_start)];
      continue;
    }
    REQUIRE(current != nullptr);
    current->push_back(std::stod(line));
  }
  return sections;
}

} // namespace

TEST_CASE("cross_correlate matches scipy.signal.correlate full mode", "[pick][cross_correlation]") {
  for (const char* name :
       {"random_257_100", "random_40_173", "shot_1000", "single_1_1", "tiny_3_2"}) {
    auto reference = read_reference(name);
    const std::vector<double> full = cross_correlate(reference["output"], reference["input"]);
    INFO(name);
    REQUIRE(full.size() == reference["full"].size());
    double scale = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < full.size(); ++k) {
      scale = std::max(scale, std::abs(reference["full"][k]));
      worst = std::max(worst, std::abs(full[k] - reference["full"][k]));
    }
    CHECK(worst <= 1e-9 * scale);
  }
  CHECK_THROWS_WITH(cross_correlate({}, std::vector<double>{1.0}),
                    Catch::Contains("at least one sample"));
}

TEST_CASE("Cross-correlation of an exact-delay shot is exact to 1e-3 dt",
          "[pick][cross_correlation]") {
  for (const double fraction : {0.0, 0.1, 0.25, 0.5, 0.73, 0.9}) {
    SyntheticShotOptions options = thesis_shot();
    options.path.travel_time_s = (1012.0 + fraction) * dt_s;
    const CrossCorrelationPicks picks = cross_correlation_picks(shot_view(synthetic_shot(options)));
    INFO("delay 1012 + " << fraction << " samples");
    for (const Pick* pick : {&picks.first_major, &picks.global}) {
      REQUIRE(pick->found);
      CHECK(std::abs(pick->travel_time_s - options.path.travel_time_s) < 1e-3 * dt_s);
      CHECK(pick->polarity == 1);
      CHECK(pick->quality > 0.99999);
      CHECK(std::isnan(pick->input_time_s));
    }
  }
}

TEST_CASE("Cross-correlation stays within its noise bounds", "[pick][cross_correlation]") {
  // Bounds scale with the noise amplitude: 0.1 dt at 40 dB, 1 dt at 20 dB, 3 dt at 10 dB.
  for (const auto& [snr_db, bound_s] :
       {std::pair{40.0, 0.1 * dt_s}, std::pair{20.0, 1.0 * dt_s}, std::pair{10.0, 3.0 * dt_s}})
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const CrossCorrelationPicks picks = cross_correlation_picks(
          shot_view(synthetic_shot(thesis_shot(no_attenuation, snr_db, seed))));
      INFO("SNR " << snr_db << " dB, seed " << seed);
      REQUIRE(picks.global.found);
      CHECK(std::abs(picks.global.travel_time_s - travel_s) < bound_s);
      CHECK(picks.first_major.travel_time_s == picks.global.travel_time_s);
    }
}

TEST_CASE("Cross-correlation through an attenuating path stays within 0.5 % of T",
          "[pick][cross_correlation]") {
  for (const double q : {10.0, 20.0, 30.0})
    for (const double snr_db : {no_noise, 20.0}) {
      const CrossCorrelationPicks picks =
          cross_correlation_picks(shot_view(synthetic_shot(thesis_shot(q, snr_db, 5))));
      INFO("Q " << q << ", SNR " << snr_db);
      REQUIRE(picks.first_major.found);
      // The opposite-sign side lobe half a period early reaches 62 % of the main one at Q = 10;
      // the first major peak must not take it.
      CHECK(std::abs(picks.first_major.travel_time_s - travel_s) < 0.005 * travel_s);
      CHECK(std::abs(picks.global.travel_time_s - travel_s) < 0.005 * travel_s);
    }
}

TEST_CASE("Cross-correlation tells the first major peak from the global one",
          "[pick][cross_correlation]") {
  // Direct arrival at 0.8 ms with 70 % of the amplitude of a later one at 1.6 ms.
  OwnedShot shot;
  shot.input = sampled_pulse(0.0, 1.0);
  const auto direct = sampled_pulse(0.8e-3, 0.7e-3);
  const auto later = sampled_pulse(1.6e-3, 1e-3);
  shot.output.resize(direct.size());
  for (std::size_t i = 0; i < direct.size(); ++i) shot.output[i] = -(direct[i] + later[i]);

  const CrossCorrelationPicks picks = cross_correlation_picks(shot.view());
  REQUIRE(picks.first_major.found);
  REQUIRE(picks.global.found);
  CHECK(picks.first_major.travel_time_s == Approx(0.8e-3).margin(1e-3 * dt_s));
  CHECK(picks.global.travel_time_s == Approx(1.6e-3).margin(1e-3 * dt_s));
  CHECK(picks.first_major.polarity == -1);
  CHECK(picks.global.polarity == -1);
  CHECK(picks.first_major.quality < picks.global.quality);

  // A major fraction above 70 % leaves only the global peak.
  const CrossCorrelationPicks strict = cross_correlation_picks(shot.view(), {}, {0.8});
  CHECK(strict.first_major.travel_time_s == Approx(1.6e-3).margin(1e-3 * dt_s));
  // A window that ends between the arrivals sees only the direct one.
  const CrossCorrelationPicks early = cross_correlation_picks(shot.view(), {0.0, 1.2e-3});
  CHECK(early.global.travel_time_s == Approx(0.8e-3).margin(1e-3 * dt_s));
  // A window that cuts the later arrival's peak off has no global peak inside it.
  const CrossCorrelationPicks cut = cross_correlation_picks(shot.view(), {1.2e-3, 1.58e-3});
  CHECK_FALSE(cut.global.found);
  CHECK_THAT(cut.global.note, Catch::Contains("edge"));
}

TEST_CASE("Cross-correlation from precomputed spectra equals the direct call",
          "[pick][cross_correlation]") {
  const Trace trace = synthetic_shot(thesis_shot(20.0, 20.0, 4));
  const TravelTimeWindow window{0.5e-3, 3e-3};
  const ShotSpectra spectra(shot_view(trace), window);
  const CrossCorrelationPicks direct = cross_correlation_picks(shot_view(trace), window);
  const CrossCorrelationPicks shared = cross_correlation_picks(spectra, window);
  CHECK(shared.global.travel_time_s == direct.global.travel_time_s);
  CHECK(shared.first_major.quality == direct.first_major.quality);
  // Narrower windows are served, wider ones are not.
  CHECK(cross_correlation_picks(spectra, {1e-3, 2e-3}).global.found);
  CHECK_THROWS_WITH(cross_correlation_picks(spectra, {0.0, 5e-3}),
                    Catch::Contains("padded for lags"));
  CHECK_THROWS_WITH(cross_correlation_picks(ShotSpectra{}), Catch::Contains("empty"));
}
