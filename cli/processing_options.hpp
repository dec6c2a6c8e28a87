#pragma once
// Command-line options for the processing every analysed or filtered trace goes through:
// base-line correction and one Butterworth filter applied to both channels.
#include "benderlab/signal/processing.hpp"
#include "benderlab/signal/trace.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace benderlab::cli {

struct ProcessingOptions {
  std::string baseline = "mean";
  std::optional<double> lowpass_hz;
  std::optional<double> highpass_hz;
  std::vector<double> bandpass_hz;
  int order = 1;
  bool causal = false;
  bool no_filter = false;
  std::optional<double> frequency_hz;

  // Adds --baseline, --lowpass, --highpass, --bandpass, --order, --causal, --no-filter and
  // --frequency to `app`.
  void add_options(CLI::App& app);
  // The processing asked for. Without a filter option: the thesis' low-pass (order 1, or --order) at five
  // times the drive frequency (--frequency, else the dominant frequency of `input_channel`), kept
  // below 0.4 of the sampling rate so that the default never asks for a cutoff past Nyquist.
  signal::ProcessingSettings settings(const signal::Trace& trace, const std::string& input_channel) const;
  // Throws UsageError for options that parse but contradict each other (a band-pass whose low
  // edge is not below its high edge).
  void check() const;
  // --frequency, else the dominant frequency of `input_channel` (NaN for a flat channel).
  double drive_frequency_hz(const signal::Trace& trace, const std::string& input_channel) const;

private:
  std::optional<signal::ButterworthSpec> filter(const signal::Trace& trace, const std::string& input_channel) const;
};

} // namespace benderlab::cli
