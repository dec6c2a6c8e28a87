#include <catch2/catch.hpp>

#include "benderlab/signal/shot_analysis.hpp"
#include "benderlab/signal/synthetic_shot.hpp"
#include "benderlab/signal/baseline.hpp"
#include "benderlab/signal/sos_filter.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace benderlab::signal;

namespace {

// A 5 kHz one-period sine through a path of known travel time, sampled at 1 MHz.
Trace shot(double travel_time_s, double snr_db = std::numeric_limits<double>::infinity(),
           std::uint64_t seed = 1) {
  SyntheticShotOptions o;
  o.path.travel_time_s = travel_time_s;
  o.snr_db = snr_db;
  o.seed = seed;
  return synthetic_shot(o);
}

AnalysisSettings settings(double length_m) {
  AnalysisSettings s;
  s.travel_length_m = length_m;
  s.density_kg_m3 = 1800.0;
  s.processing.filter = thesis_lowpass(5e3);
  s.input_frequency_hz = 5e3;
  return s;
}

bool has_flag(const ShotAnalysis& a, const std::string& f) {
  return std::find(a.flags.begin(), a.flags.end(), f) != a.flags.end();
}

} // namespace

TEST_CASE("every method recovers Vs of an exact-delay shot", "[analysis]") {
  // L = 0.1 m in 0.5 ms: Vs = 200 m/s, G0 = 1800 * 200^2 = 72 MPa.
  const ShotAnalysis a = analyse_shot(shot(0.5e-3), settings(0.1));
  REQUIRE(a.methods.size() == travel_time_methods().size());
  for (const auto& m : a.methods) {
    INFO(m.pick.method << ": " << m.pick.note);
    REQUIRE(m.pick.found);
    CHECK(m.vs_m_s == Approx(200.0).epsilon(0.01));
    CHECK(m.g0_pa == Approx(1800.0 * m.vs_m_s * m.vs_m_s));
  }
  CHECK(a.median_vs_m_s == Approx(200.0).epsilon(0.005));
  CHECK(a.median_g0_pa == Approx(72e6).epsilon(0.01));
}

TEST_CASE("without a drive frequency the input's dominant frequency is used", "[analysis]") {
  AnalysisSettings s = settings(0.1);
  s.input_frequency_hz.reset();
  const ShotAnalysis a = analyse_shot(shot(0.5e-3), s);
  // The spectrum of a one-cycle sine burst peaks below the drive frequency.
  CHECK(a.input_frequency_hz > 0.7 * 5e3);
  CHECK(a.input_frequency_hz < 5e3);
  CHECK(a.l_over_lambda_input == Approx(0.1 * a.input_frequency_hz / a.median_vs_m_s));
}

TEST_CASE("near-field ratio is reported and flagged below 3.33", "[analysis]") {
  // lambda = 200 / 5000 = 40 mm: 0.1 m is 2.5 wavelengths, 0.2 m (1 ms) is 5.
  const ShotAnalysis near = analyse_shot(shot(0.5e-3), settings(0.1));
  CHECK(near.l_over_lambda_input == Approx(2.5).epsilon(0.1));
  CHECK(has_flag(near, "near_field_input_below_3.33"));
  const ShotAnalysis far = analyse_shot(shot(1.0e-3), settings(0.2));
  CHECK(far.l_over_lambda_input == Approx(5.0).epsilon(0.1));
  CHECK_FALSE(has_flag(far, "near_field_input_below_3.33"));
  CHECK_FALSE(has_flag(far, "near_field_input_below_2"));
}

TEST_CASE("a known system delay is subtracted from every pick", "[analysis]") {
  AnalysisSettings s = settings(0.1);
  s.system_delay_s = 20e-6;
  const ShotAnalysis a = analyse_shot(shot(0.52e-3), s);
  CHECK(a.median_vs_m_s == Approx(200.0).epsilon(0.005));
}

TEST_CASE("receiver signal-to-noise ratio is measured and flagged below 4 dB", "[analysis]") {
  const ShotAnalysis clean = analyse_shot(shot(0.5e-3, 40.0), settings(0.1));
  CHECK(clean.receiver_snr_db > 4.0);
  CHECK_FALSE(has_flag(clean, "low_snr_below_4_db"));
  const ShotAnalysis noisy = analyse_shot(shot(0.5e-3, -6.0), settings(0.1));
  CHECK(noisy.receiver_snr_db < 4.0);
  CHECK(has_flag(noisy, "low_snr_below_4_db"));
}

TEST_CASE("a causal filter is noted with its delay and applied to both channels", "[analysis]") {
  AnalysisSettings s = settings(0.1);
  s.processing.causal_filter = true;
  const ShotAnalysis a = analyse_shot(shot(0.5e-3), s);
  const bool noted = std::any_of(a.notes.begin(), a.notes.end(), [](const std::string& n) {
    return n.find("causal") != std::string::npos && n.find("delays") != std::string::npos;
  });
  CHECK(noted);
  // The same filter on both channels, exactly: the processed input is the causally filtered input.
  const Trace raw = shot(0.5e-3);
  const Trace expected = filter_causal(subtract_pretrigger_mean(raw, 0.0), design_butterworth(thesis_lowpass(5e3), 1e6));
  for (const char* channel : {"input", "output"}) {
    const auto& got = a.processed.channel(channel).values;
    const auto& want = expected.channel(channel).values;
    REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < got.size(); i += 97) CHECK(got[i] == Approx(want[i]).margin(1e-12));
  }
}

TEST_CASE("a shot without any travel time reports no numbers rather than zeros", "[analysis]") {
  AnalysisSettings s = settings(0.1);
  s.system_delay_s = 2e-3; // longer than every pick: no positive travel time is left
  const ShotAnalysis a = analyse_shot(shot(0.5e-3), s);
  CHECK(std::isnan(a.median_vs_m_s));
  CHECK(std::isnan(a.median_g0_pa));
  CHECK(std::isnan(a.method_spread_percent));
  CHECK(std::isnan(a.l_over_lambda_input));
  CHECK(has_flag(a, "no_travel_time"));
  const std::vector<ShotAnalysis> shots{a, a};
  const StepAnalysis step = summarise_step(shots, s);
  CHECK(std::isnan(step.mean_median_vs_m_s));
  CHECK(std::isnan(step.methods.front().mean_vs_m_s));
}

TEST_CASE("an inverted receiver is flagged when the methods disagree on polarity", "[analysis]") {
  SyntheticShotOptions o;
  o.path.travel_time_s = 0.5e-3;
  o.path.gain = -1e-3; // receiver wired the other way round
  const ShotAnalysis a = analyse_shot(synthetic_shot(o), settings(0.1));
  CHECK(has_flag(a, "polarity_disagrees"));
  AnalysisSettings either = settings(0.1);
  either.first_main_peak.polarity = PolarityRule::either;
  const ShotAnalysis b = analyse_shot(synthetic_shot(o), either);
  CHECK(b.methods[0].vs_m_s == Approx(200.0).epsilon(0.01)); // first main peak of either sign
}

TEST_CASE("a DC offset left in the record does not count as receiver noise", "[analysis]") {
  const Trace clean = shot(0.5e-3, 30.0);
  std::vector<Channel> offset = clean.channels();
  for (double& v : offset[1].values) v += 0.5; // 500 mV offset on a 1 mV receiver signal
  AnalysisSettings s = settings(0.1);
  s.processing.baseline = BaselineCorrection::none;
  const double with_offset = analyse_shot(clean.with_channels(offset), s).receiver_snr_db;
  const double without = analyse_shot(clean, settings(0.1)).receiver_snr_db;
  CHECK(with_offset == Approx(without).margin(0.01));
}

TEST_CASE("a clipped receiver never gives an infinite first deflection", "[analysis]") {
  const Trace clean = shot(0.5e-3);
  std::vector<Channel> clipped = clean.channels();
  const double limit = 0.3e-3; // the receiver saturates at 30 % of its peak
  for (double& v : clipped[1].values) v = std::clamp(v, -limit, limit);
  const ShotAnalysis a = analyse_shot(clean.with_channels(clipped), settings(0.1));
  for (const auto& m : a.methods)
    if (m.pick.found) CHECK(std::isfinite(m.travel_time_s));
}

TEST_CASE("characteristic points outside the travel-time window are not picks", "[analysis]") {
  AnalysisSettings s = settings(0.1);
  s.window = {0.52e-3, 2e-3}; // the true travel time, 0.5 ms, is excluded
  const ShotAnalysis a = analyse_shot(shot(0.5e-3), s);
  // Sub-sample refinement may move a peak up to half a sample (1 us here) past the window edge.
  for (const auto& m : a.methods) {
    INFO(m.pick.method << ": " << m.pick.note);
    if (m.pick.found) CHECK(m.pick.travel_time_s >= 0.52e-3 - 0.5e-6);
  }
}

TEST_CASE("analysis settings are validated with the value at fault", "[analysis]") {
  AnalysisSettings s = settings(0.1);
  s.methods = {"first_main_peak", "psychic"};
  CHECK_THROWS_WITH(analyse_shot(shot(0.5e-3), s), Catch::Contains("unknown method 'psychic'"));
  s = settings(-0.1);
  CHECK_THROWS_WITH(analyse_shot(shot(0.5e-3), s), Catch::Contains("travel length"));
  s = settings(0.1);
  s.output_channel = "CH9";
  CHECK_THROWS_WITH(analyse_shot(shot(0.5e-3), s), Catch::Contains("CH9"));
}

TEST_CASE("repeated shots of a step give the mean and the max-min spread", "[analysis]") {
  const AnalysisSettings s = settings(0.1);
  std::vector<ShotAnalysis> shots;
  for (double t : {0.495e-3, 0.5e-3, 0.505e-3}) shots.push_back(analyse_shot(shot(t), s));
  const StepAnalysis step = summarise_step(shots, s);
  // Vs = 0.1/t: 202.02, 200, 198.02 -> mean 200.01, spread 2.0 %.
  CHECK(step.mean_median_vs_m_s == Approx(200.01).epsilon(0.005));
  CHECK(step.median_spread_percent == Approx(2.0).epsilon(0.1));
  CHECK(std::find(step.flags.begin(), step.flags.end(), "repeat_spread_above_1.5_percent") != step.flags.end());
  REQUIRE(step.cross_spectrum_all_shots.has_value());
}

TEST_CASE("a sample too large to analyse is refused naming its channel, sample and time", "[analysis]") {
  // 1e308 squared is inf: the correlations turned NaN and the peak search ran past its range.
  const Trace good = shot(0.5e-3);
  std::vector<Channel> channels = good.channels();
  channels[1].values[6] = 1e308;
  const Trace overflowing(good.t0(), good.dt(), channels);
  CHECK_THROWS_WITH(analyse_shot(overflowing, settings(0.1)),
                    Catch::Contains("channel '" + channels[1].name + "' holds 1e+308 at sample 6") &&
                        Catch::Contains("beyond 1e+100"));
  channels[1].values[6] = 1e99; // large but analysable
  CHECK_NOTHROW(analyse_shot(Trace(good.t0(), good.dt(), channels), settings(0.1)));
}

TEST_CASE("what the reader assumed is the first of the shot's flags", "[analysis]") {
  const Trace good = shot(0.5e-3);
  SourceInfo source = good.source();
  source.assumptions = {"time_unit_assumed_s"};
  const ShotAnalysis a = analyse_shot(Trace(good.t0(), good.dt(), good.channels(), source), settings(0.1));
  REQUIRE_FALSE(a.flags.empty());
  CHECK(a.flags.front() == "time_unit_assumed_s");
  CHECK_FALSE(has_flag(analyse_shot(good, settings(0.1)), "time_unit_assumed_s"));
}
