// Signal throughput: parsing of scope CSV files (MB/s) and end-to-end analysis of 10,000-sample
// two-channel shots with every travel-time method (traces/s). Not part of ctest.
//   build/bench/bench_signal [--benchmark_filter=...]
#include "benderlab/signal/io/scope_reader.hpp"
#include "benderlab/signal/io/trace_csv_writer.hpp"
#include "benderlab/signal/shot_analysis.hpp"
#include "benderlab/signal/sos_filter.hpp"
#include "benderlab/signal/synthetic_shot.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace benderlab::signal;

Trace ten_thousand_sample_shot() {
  SyntheticShotOptions o;
  o.samples = 10000;
  o.path.travel_time_s = 0.5e-3;
  o.path.quality_factor = 30.0;
  o.snr_db = 30.0;
  return synthetic_shot(o);
}

// The shot as our own CSV writer writes it (17 significant digits: the worst case for parsing).
std::string generic_csv_text(const Trace& t) {
  const auto path = std::filesystem::temp_directory_path() / "benderlab-bench-shot.csv";
  io::write_trace_csv(t, path);
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  std::filesystem::remove(path);
  return s.str();
}

// The shot in a Keysight InfiniiVision layout (engineering notation with explicit signs).
std::string keysight_text(const Trace& t) {
  std::string text = "x-axis,1,2\nsecond,Volt,Volt\n";
  char row[96];
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::snprintf(row, sizeof row, "%+.8E,%+.8E,%+.8E\n", t.time(i), t.channel(0).values[i], t.channel(1).values[i]);
    text += row;
  }
  return text;
}

// The channel as an 8-bit scope digitises it: 256 levels spanning 1.25 x its largest |value|
// (a trace filling most of the screen), so the file holds 3-4 significant digits as real ones do.
std::vector<double> eight_bit(const std::vector<double>& values) {
  double largest = 0.0;
  for (double v : values) largest = std::max(largest, std::abs(v));
  const double step = 2.5 * largest / 256.0;
  std::vector<double> levels(values.size());
  std::transform(values.begin(), values.end(), levels.begin(),
                 [step](double v) { return step * std::round(v / step); });
  return levels;
}

// The shot as a Rigol DS1000Z writes it: sample numbers, 8-bit values in "%.2e", a trailing comma.
std::string rigol_text(const Trace& t) {
  const std::vector<double> input = eight_bit(t.channel(0).values), output = eight_bit(t.channel(1).values);
  char row[96];
  std::snprintf(row, sizeof row, "X,CH1,CH2,Start,Increment,\nSequence,Volt,Volt,%e,%e\n", t.t0(), t.dt());
  std::string text = row;
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::snprintf(row, sizeof row, "%zu,%.2e,%.2e,\n", i, input[i], output[i]);
    text += row;
  }
  return text;
}

// The shot as a Tektronix MSO writes it: a key-value header, a time column and 8-bit values in
// shortest form ("0.0800" style, at most 4 significant digits).
std::string tektronix_mso_text(const Trace& t) {
  const std::vector<double> input = eight_bit(t.channel(0).values), output = eight_bit(t.channel(1).values);
  char row[96];
  std::snprintf(row, sizeof row, "Model,MSO54\nHorizontal Units,S,S\nSample Interval,%g,%g\n", t.dt(), t.dt());
  std::string text = row;
  std::snprintf(row, sizeof row, "Record Length,%zu,%zu\nVertical Units,V,V\nZero Index,%.0f\n", t.size(), t.size(),
                -t.t0() / t.dt());
  text += row;
  text += ",,\nLabel,TX,RX\nTIME,CH1,CH2\n";
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::snprintf(row, sizeof row, "%.7e,%.4g,%.4g\n", t.time(i), input[i], output[i]);
    text += row;
  }
  return text;
}

void parse(benchmark::State& state, const std::string& text) {
  for (auto _ : state) benchmark::DoNotOptimize(io::read_scope_text(text, "bench.csv"));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_parse_generic_csv(benchmark::State& state) { parse(state, generic_csv_text(ten_thousand_sample_shot())); }
void BM_parse_keysight_csv(benchmark::State& state) { parse(state, keysight_text(ten_thousand_sample_shot())); }
void BM_parse_rigol_8bit_csv(benchmark::State& state) { parse(state, rigol_text(ten_thousand_sample_shot())); }
void BM_parse_tektronix_mso_8bit_csv(benchmark::State& state) {
  parse(state, tektronix_mso_text(ten_thousand_sample_shot()));
}

AnalysisSettings all_methods() {
  AnalysisSettings s;
  s.travel_length_m = 0.1;
  s.density_kg_m3 = 1800.0;
  s.input_channel = "input [V]";
  s.output_channel = "output [V]";
  s.processing.filter = thesis_lowpass(5e3);
  return s;
}

// Read + base line + zero-phase filter + every picker + Vs, G0, flags: what `analyse` does per file.
void end_to_end(benchmark::State& state, const std::string& text) {
  const Trace probe = io::read_scope_text(text, "bench.csv");
  AnalysisSettings s = all_methods();
  s.input_channel = probe.channel(0).name;
  s.output_channel = probe.channel(1).name;
  for (auto _ : state) benchmark::DoNotOptimize(analyse_shot(io::read_scope_text(text, "bench.csv"), s));
  state.SetItemsProcessed(state.iterations());
}

void BM_end_to_end_generic_csv(benchmark::State& state) { end_to_end(state, generic_csv_text(ten_thousand_sample_shot())); }
void BM_end_to_end_rigol_8bit_csv(benchmark::State& state) { end_to_end(state, rigol_text(ten_thousand_sample_shot())); }
void BM_end_to_end_tektronix_mso_8bit_csv(benchmark::State& state) {
  end_to_end(state, tektronix_mso_text(ten_thousand_sample_shot()));
}

void BM_analyse_shot_all_methods(benchmark::State& state) {
  const Trace shot = ten_thousand_sample_shot();
  AnalysisSettings s = all_methods();
  s.input_channel = "input";
  s.output_channel = "output";
  for (auto _ : state) benchmark::DoNotOptimize(analyse_shot(shot, s));
  state.SetItemsProcessed(state.iterations());
}

void BM_zero_phase_lowpass_order(benchmark::State& state) {
  const Trace shot = ten_thousand_sample_shot();
  const SosFilter sos = design_butterworth(ButterworthSpec::lowpass(static_cast<int>(state.range(0)), 25e3), 1e6);
  for (auto _ : state) benchmark::DoNotOptimize(sosfiltfilt(sos, shot.channel(1).values));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(shot.size()));
}

} // namespace

BENCHMARK(BM_parse_generic_csv)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_parse_keysight_csv)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_parse_rigol_8bit_csv)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_parse_tektronix_mso_8bit_csv)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_analyse_shot_all_methods)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_end_to_end_generic_csv)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_end_to_end_rigol_8bit_csv)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_end_to_end_tektronix_mso_8bit_csv)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_zero_phase_lowpass_order)->Arg(1)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
