#pragma once
// One bender-element shot from raw trace to Vs and G0 by every method, with the checks a
// researcher needs to trust the number: base-line correction, the same Butterworth filter on
// both channels, every travel-time picker, the median and spread across methods, the near-field
// ratio L/lambda at the input and the received frequency, and the receiver's signal-to-noise
// ratio. The same code serves real scope files and virtual DEM traces. SI units.
#include "benderlab/signal/butterworth.hpp"
#include "benderlab/signal/characteristic_points.hpp"
#include "benderlab/signal/cross_correlation.hpp"
#include "benderlab/signal/cross_spectrum.hpp"
#include "benderlab/signal/first_main_peak.hpp"
#include "benderlab/signal/pick.hpp"
#include "benderlab/signal/processing.hpp"
#include "benderlab/signal/trace.hpp"

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace benderlab::signal {

// Names of every travel-time method, in the order results are reported.
const std::vector<std::string>& travel_time_methods();

struct AnalysisSettings {
  double travel_length_m = 0.0;  // tip-to-tip distance L, > 0
  double density_kg_m3 = 0.0;    // rho for G0 = rho Vs^2, > 0
  std::string input_channel = "input";
  std::string output_channel = "output";
  ProcessingSettings processing;          // base line and filter, before any pick
  double system_delay_s = 0.0;           // known delay of the equipment, subtracted from every pick
  // The drive frequency when known (virtual tests; a scope file does not record it). Without it
  // the input's dominant spectral frequency stands in: for a one-cycle sine burst that is about
  // 0.84 of the drive frequency, so L/lambda then errs on the safe (lower) side.
  std::optional<double> input_frequency_hz;
  TravelTimeWindow window;               // physically admissible travel times
  std::vector<std::string> methods;      // empty: all of travel_time_methods()
  FirstMainPeakOptions first_main_peak;
  // Each characteristic point of the output timed from the same point of the input (bump to
  // bump, ...), the way the first main peak is timed peak to peak.
  CharacteristicPointOptions characteristic_points{.reference = CharacteristicReference::same_input_point};
  CrossCorrelationOptions cross_correlation;
  CrossSpectrumOptions cross_spectrum;
};

// The thesis' filter, made objective: order-1 low-pass with its cutoff at five times the input
// frequency: the pulse loses < 2 % of its amplitude per pass (< 4 % zero-phase) while noise
// well above the pulse band is cut.
ButterworthSpec thesis_lowpass(double input_frequency_hz);

struct MethodResult {
  Pick pick;                 // as the picker returned it (times before the system delay)
  double travel_time_s = std::numeric_limits<double>::quiet_NaN(); // pick - system delay
  double vs_m_s = std::numeric_limits<double>::quiet_NaN();
  double g0_pa = std::numeric_limits<double>::quiet_NaN();
};

struct ShotAnalysis {
  // Every number starts as NaN ("no result"), never 0.
  explicit ShotAnalysis(Trace processed_trace) : processed(std::move(processed_trace)) {}

  Trace processed;                   // the analysed channels, base-line corrected and filtered
  std::vector<MethodResult> methods; // in the order of travel_time_methods()
  double median_vs_m_s = std::numeric_limits<double>::quiet_NaN();
  double median_g0_pa = std::numeric_limits<double>::quiet_NaN();
  double method_spread_percent = std::numeric_limits<double>::quiet_NaN(); // (max-min)/median Vs
  double input_frequency_hz = std::numeric_limits<double>::quiet_NaN();
  double received_frequency_hz = std::numeric_limits<double>::quiet_NaN();
  double l_over_lambda_input = std::numeric_limits<double>::quiet_NaN();
  double l_over_lambda_received = std::numeric_limits<double>::quiet_NaN();
  double receiver_snr_db = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> flags; // machine-readable warnings, e.g. "near_field_input_below_3.33"
  std::vector<std::string> notes; // what was done, in words (filter, baseline, delays)
};

// The largest |sample| analysed: squares summed over a billion samples stay finite (1e209), so
// correlations, spectra and energies cannot overflow into inf or NaN.
inline constexpr double largest_analysable_sample = 1e100;

// Throws std::invalid_argument for bad settings (length, density, unknown method or channel) and
// for a sample that is not finite or beyond largest_analysable_sample, naming its channel and time.
ShotAnalysis analyse_shot(const Trace& trace, const AnalysisSettings& settings);

// Repeated shots of one stress step (the thesis takes three): per-method mean Vs and max-min
// spread in percent, and the cross-spectrum pick of all shots together (coherence-limited band).
struct StepMethodSummary {
  std::string method;
  std::size_t shots_found = 0;
  double mean_vs_m_s = std::numeric_limits<double>::quiet_NaN();
  double spread_percent = std::numeric_limits<double>::quiet_NaN();
};
struct StepAnalysis {
  std::vector<StepMethodSummary> methods;
  double mean_median_vs_m_s = std::numeric_limits<double>::quiet_NaN();
  double median_spread_percent = std::numeric_limits<double>::quiet_NaN();
  std::optional<CrossSpectrumPick> cross_spectrum_all_shots; // when >= 2 shots share a time base
  std::vector<std::string> flags;
};
StepAnalysis summarise_step(std::span<const ShotAnalysis> shots, const AnalysisSettings& settings);

} // namespace benderlab::signal
