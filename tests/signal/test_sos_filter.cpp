#include <catch2/catch.hpp>

#include "benderlab/signal/butterworth.hpp"
#include "benderlab/signal/sos_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

using benderlab::signal::Biquad;
using benderlab::signal::ButterworthSpec;
using benderlab::signal::Channel;
using benderlab::signal::default_padlen;
using benderlab::signal::design_butterworth;
using benderlab::signal::filter_causal;
using benderlab::signal::filter_zero_phase;
using benderlab::signal::FilterBand;
using benderlab::signal::frequency_response;
using benderlab::signal::sosfilt;
using benderlab::signal::SosFilter;
using benderlab::signal::sosfiltfilt;
using benderlab::signal::Trace;

namespace {

constexpr double filter_rate_hz = 500e3;
constexpr std::size_t signal_length = 3000;

// The generators of generate_filter_reference.py, reproduced bit for bit (noise) or to the
// last digit of sin() (pulse), so that scipy's outputs can be checked without storing inputs.
std::vector<double> lcg_noise(std::size_t n, std::uint64_t state) {
  std::vector<double> x(n);
  for (auto& v : x) {
    state = 6364136223846793005ULL * state + 1442695040888963407ULL;
    v = static_cast<double>(state >> 11) * 0x1p-53 - 0.5;
  }
  return x;
}

std::vector<double> sine_pulse(std::size_t n, double rate_hz) {
  std::vector<double> x(n, 0.2);
  for (std::size_t i = 500; i < 600; ++i)
    x[i] += std::sin(2.0 * std::numbers::pi * 5e3 * static_cast<double>(i - 500) / rate_hz);
  return x;
}

const std::map<std::string, std::vector<double>>& test_signals() {
  static const std::map<std::string, std::vector<double>> signals{
      {"noise", lcg_noise(signal_length, 12345)},
      {"pulse", sine_pulse(signal_length, filter_rate_hz)}};
  return signals;
}

struct ReferenceOutput {
  std::string signal, method, padlen; // padlen "-" = scipy's default
  std::size_t length;                 // samples of the filtered signal
  std::vector<std::size_t> index;     // which samples are stored
  std::vector<double> value;
};

struct ReferenceFilter {
  std::string name;
  SosFilter sos; // scipy's coefficients, so that filtering is tested apart from the design
  std::size_t shortest_length; // fewest samples scipy's sosfiltfilt accepts
  std::vector<ReferenceOutput> outputs;
};

std::vector<ReferenceFilter> read_reference_filters() {
  const std::string path = BENDERLAB_TEST_DATA_DIR "/scipy/filter_outputs.txt";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<ReferenceFilter> filters;
  std::string tag, band;
  int order = 0;
  double low = 0.0, high = 0.0, rate = 0.0, a0 = 0.0;
  std::size_t n_sections = 0, n_outputs = 0;
  ReferenceFilter f;
  while (in >> tag >> f.name >> band >> order >> low >> high >> rate >> n_sections >>
         f.shortest_length >> n_outputs) {
    if (tag != "filter") throw std::runtime_error(path + ": expected 'filter', got " + tag);
    f.sos.assign(n_sections, Biquad{});
    for (auto& q : f.sos) in >> q.b0 >> q.b1 >> q.b2 >> a0 >> q.a1 >> q.a2;
    f.outputs.assign(n_outputs, ReferenceOutput{});
    for (auto& out : f.outputs) {
      std::size_t count = 0;
      in >> tag >> out.signal >> out.method >> out.padlen >> out.length >> count;
      if (tag != "output") throw std::runtime_error(path + ": expected 'output', got " + tag);
      out.index.resize(count);
      out.value.resize(count);
      for (std::size_t k = 0; k < count; ++k) in >> out.index[k] >> out.value[k];
    }
    if (!in) throw std::runtime_error(path + ": truncated block for filter " + f.name);
    filters.push_back(f);
  }
  return filters;
}

// max |y - y_ref| / max |y_ref| over the stored samples: pointwise relative error is
// meaningless where the output crosses zero.
double norm_relative_error(const std::vector<double>& y, const ReferenceOutput& ref) {
  double error = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < ref.index.size(); ++k) {
    error = std::max(error, std::abs(y.at(ref.index[k]) - ref.value[k]));
    scale = std::max(scale, std::abs(ref.value[k]));
  }
  return error / scale;
}

std::vector<double> first_samples(const std::vector<double>& x, std::size_t n) {
  return {x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n)};
}

// Runs `filtering` on every stored scipy output of `method` and checks it to 1e-9.
template <class Filtering>
void check_against_scipy(const std::string& method, bool use_default_padlen, Filtering filtering) {
  std::size_t checked = 0;
  for (const ReferenceFilter& f : read_reference_filters())
    for (const ReferenceOutput& out : f.outputs) {
      if (out.method != method || (use_default_padlen != (out.padlen == "-"))) continue;
      INFO(f.name << " on " << out.signal << " (" << out.length << " samples), padlen "
                  << out.padlen);
      const std::vector<double> x = first_samples(test_signals().at(out.signal), out.length);
      const std::vector<double> y = filtering(f.sos, x, out.padlen);
      REQUIRE(y.size() == out.length);
      CHECK(norm_relative_error(y, out) <= 1e-9);
      ++checked;
    }
  CHECK(checked > 0);
}

} // namespace

TEST_CASE("sosfilt matches scipy sosfilt on noise and on a sine pulse", "[sos_filter]") {
  check_against_scipy("sosfilt", true,
                      [](const SosFilter& sos, const std::vector<double>& x, const std::string&) {
                        return sosfilt(sos, x);
                      });
}

TEST_CASE("sosfiltfilt matches scipy sosfiltfilt with the default padlen", "[sos_filter]") {
  // Includes, per filter, the shortest signal scipy accepts, where padding is most of the input.
  check_against_scipy("sosfiltfilt", true,
                      [](const SosFilter& sos, const std::vector<double>& x, const std::string&) {
                        return sosfiltfilt(sos, x);
                      });
}

TEST_CASE("sosfiltfilt matches scipy sosfiltfilt with an explicit padlen", "[sos_filter]") {
  check_against_scipy(
      "sosfiltfilt", false,
      [](const SosFilter& sos, const std::vector<double>& x, const std::string& padlen) {
        return sosfiltfilt(sos, x, std::stoul(padlen));
      });
}

TEST_CASE("sosfiltfilt refuses signals no longer than padlen where scipy does", "[sos_filter]") {
  for (const ReferenceFilter& f : read_reference_filters()) {
    INFO(f.name);
    const std::size_t padlen = f.shortest_length - 1;
    CHECK(default_padlen(f.sos) == padlen);
    const std::vector<double> x(f.shortest_length, 1.0);
    CHECK_NOTHROW(sosfiltfilt(f.sos, x));
    CHECK_THROWS_WITH(sosfiltfilt(f.sos, first_samples(x, padlen)),
                      Catch::Contains("has " + std::to_string(padlen) + " samples") &&
                          Catch::Contains("padlen = " + std::to_string(padlen)));
  }
  const SosFilter lp = design_butterworth(ButterworthSpec::lowpass(1, 20e3), filter_rate_hz);
  CHECK_THROWS_WITH(sosfiltfilt(lp, std::vector<double>{}, 0), Catch::Contains("has 0 samples"));
  const std::vector<double> one_sample = sosfiltfilt(lp, std::vector<double>{2.5}, 0);
  REQUIRE(one_sample.size() == 1);
  CHECK(one_sample[0] == Approx(2.5).epsilon(1e-12));
}

TEST_CASE("Zero-phase filtering keeps a constant signal unchanged", "[sos_filter]") {
  // Steady-state initial conditions: a low-pass of DC gain 1 has nothing to settle.
  const std::vector<double> constant(200, -3.25);
  for (int order = 1; order <= 8; ++order) {
    INFO("order " << order);
    const SosFilter lp = design_butterworth(ButterworthSpec::lowpass(order, 5e3), filter_rate_hz);
    for (double y : sosfiltfilt(lp, constant)) CHECK(y == Approx(-3.25).epsilon(1e-9));
    const SosFilter hp = design_butterworth(ButterworthSpec::highpass(order, 5e3), filter_rate_hz);
    for (double y : sosfiltfilt(hp, constant)) CHECK(y == Approx(0.0).margin(1e-9));
  }
}

TEST_CASE("Filters without sections are refused", "[sos_filter]") {
  const std::vector<double> x{1.0, 2.0, 3.0};
  CHECK_THROWS_WITH(sosfilt({}, x), Catch::Contains("sosfilt: the filter has no sections"));
  CHECK_THROWS_WITH(sosfiltfilt({}, x), Catch::Contains("no sections"));
  CHECK_THROWS_WITH(frequency_response({}, 1.0, 10.0), Catch::Contains("no sections"));
}

TEST_CASE("Trace filtering filters every channel and keeps the time base", "[sos_filter]") {
  const Trace trace(-1e-3, 2e-6,
                    {{"input", "V", lcg_noise(400, 1)}, {"output", "mV", lcg_noise(400, 2)}},
                    {"shot.csv", "tektronix", "TBS1052B", 0.0, {}});
  const SosFilter lp = design_butterworth(ButterworthSpec::lowpass(2, 20e3), 500e3);
  const Trace causal = filter_causal(trace, lp);
  const Trace zero_phase = filter_zero_phase(trace, lp);
  for (const Trace* t : {&causal, &zero_phase}) {
    CHECK(t->t0() == trace.t0());
    CHECK(t->dt() == trace.dt());
    CHECK(t->source().file == "shot.csv");
    CHECK(t->channel(1).name == "output");
    CHECK(t->channel(1).unit == "mV");
  }
  for (std::size_t c = 0; c < 2; ++c) {
    CHECK(causal.channel(c).values == sosfilt(lp, trace.channel(c).values));
    CHECK(zero_phase.channel(c).values == sosfiltfilt(lp, trace.channel(c).values));
  }
  CHECK(trace.channel(0).values == lcg_noise(400, 1)); // the input is untouched
}

// Reference: |H| and arg H from scipy sosfreqz; the group delay summed root by root over the
// poles and zeros of scipy's butter(output='zpk') (README.md says why not scipy group_delay).
// The filters are designed here; their design is checked against scipy elsewhere.
TEST_CASE("frequency_response matches scipy sosfreqz and the delay of the scipy poles and zeros",
          "[sos_filter]") {
  std::ifstream in(BENDERLAB_TEST_DATA_DIR "/scipy/frequency_response.txt");
  REQUIRE(in);
  std::string tag, band;
  int order = 0;
  double low = 0.0, high = 0.0, rate = 0.0, f = 0.0, magnitude = 0.0, phase = 0.0, delay = 0.0;
  std::size_t checked = 0;
  while (in >> tag >> band >> order >> low >> high >> rate >> f >> magnitude >> phase >> delay) {
    REQUIRE(tag == "response");
    INFO(band << " order " << order << " at " << f << " Hz");
    const FilterBand b = band == "lowpass"    ? FilterBand::lowpass
                         : band == "highpass" ? FilterBand::highpass
                                              : FilterBand::bandpass;
    const auto r = frequency_response(design_butterworth({b, order, low, high}, rate), f, rate);
    CHECK(r.magnitude == Approx(magnitude).epsilon(1e-9));
    CHECK(r.phase_rad == Approx(phase).margin(1e-9));
    CHECK(r.group_delay_s == Approx(delay).epsilon(1e-9));
    ++checked;
  }
  CHECK(checked == 30);
}

TEST_CASE("frequency_response gives the analytic delay of simple sections", "[sos_filter]") {
  const double fs = 1000.0;
  // z^-2: a pure two-sample delay at every frequency.
  const auto delay = frequency_response({{0.0, 0.0, 1.0, 0.0, 0.0}}, 123.0, fs);
  CHECK(delay.magnitude == Approx(1.0).epsilon(1e-14));
  CHECK(delay.group_delay_s == Approx(2.0 / fs).epsilon(1e-12));
  CHECK(delay.phase_rad == Approx(-2.0 * 2.0 * std::numbers::pi * 123.0 / fs).epsilon(1e-12));
  // Two-point average: |H| = cos(w / 2), half a sample late.
  const auto average = frequency_response({{0.5, 0.5, 0.0, 0.0, 0.0}}, 200.0, fs);
  CHECK(average.magnitude == Approx(std::cos(std::numbers::pi * 200.0 / fs)).epsilon(1e-12));
  CHECK(average.group_delay_s == Approx(0.5 / fs).epsilon(1e-12));
}

TEST_CASE("frequency_response refuses frequencies outside 0 to fs/2 and transmission zeros",
          "[sos_filter]") {
  const SosFilter lp = design_butterworth(ButterworthSpec::lowpass(2, 20e3), 500e3);
  CHECK_THROWS_AS(frequency_response(lp, -1.0, 500e3), std::invalid_argument);
  CHECK_THROWS_WITH(frequency_response(lp, 250001.0, 500e3),
                    Catch::Contains("frequency 250001 Hz must lie in [0, fs/2]"));
  CHECK_THROWS_WITH(frequency_response(lp, 1e3, -5.0), Catch::Contains("got -5 Hz"));
  CHECK_THROWS_AS(frequency_response(lp, 250e3, 500e3), std::domain_error);
}
