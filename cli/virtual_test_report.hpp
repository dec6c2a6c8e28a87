#pragma once
// The output of a virtual bender-element test, shared by `benderlab run` and `benderlab bender`:
// runs the planned test with a progress bar, analyses every receiver with every method, fits
// arrival time against distance, prints Vs and G0 by method (or one JSON object), and writes
// DIR/shot.csv (a scope-like table `benderlab analyse` reads), DIR/shot.h5 (the same signals and
// the receiver distances, waves/shot_file.hpp), DIR/shot.png (input and top
// receiver with every pick) and DIR/arrivals.png (arrival time against distance per method).
#include "benderlab/dem/system.hpp"
#include "benderlab/waves/bender_test.hpp"
#include "benderlab/waves/static_shear_probe.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace benderlab::cli {

struct VirtualTestSpec {
  std::string title;
  dem::SceneState<2> state;
  dem::SystemSettings system;
  waves::BenderTestSettings test;
  double travel_length_m = 0.0;     // transmitter to the "output" receiver
  double bulk_density_kg_m3 = 0.0;  // for G0 = rho Vs^2 (pseudo-2-D convention stated in notes)
  double static_shear_modulus_pa = 0.0; // mean-field (Voigt) G of the contact network
  std::optional<waves::StaticProbeResult> static_probe; // relaxed G from a small static shear
  double cutoff_frequency_hz = 0.0;
  std::optional<double> theory_vs_m_s;  // analytic long-wave speed, for lattices
  // Packing measures printed and in the JSON "specimen" object (name, value; units in the name).
  std::vector<std::pair<std::string, double>> specimen_measures;
  // Effective density factors rho_eff / rho (thesis 4.8-4.11): from the DEM (mass fraction of
  // rods that carry mechanical force) and from the thesis' eq. 4.11; G0* = factor x G0.
  std::optional<double> dem_effective_density_factor;
  std::optional<double> thesis_effective_density_factor;
  std::vector<std::string> notes;       // conventions and choices, printed and in the JSON
  // Pictures of the specimen written before the test (configuration, force chains), listed with
  // the test's own files.
  std::vector<std::filesystem::path> pictures;
  // When set, a probe run as specified comes first, then this sets the pulse from the probe's Vs
  // at the top receiver (first arrival, else the median of the methods; `source` says which, for
  // the notes) before the run that is reported; or from vs_estimate_m_s, without a probe run.
  std::function<void(VirtualTestSpec& spec, double vs_m_s, const std::string& source)> retune;
  // A shear-wave speed (m/s) to retune from instead of a probe run, e.g. from a test of the same
  // specimen: the probe run (about as long as the reported one) is left out.
  std::optional<double> vs_estimate_m_s;
  // The reported test is repeated at half the amplitude (one more DEM run) to measure how linear
  // the response is.
  bool linearity_check = true;
};

struct VirtualTestOutput {
  std::filesystem::path directory;
  bool json = false;
};

// Returns the exit code (0). Throws what the run or the writers throw.
int run_virtual_test(const VirtualTestSpec& spec, const VirtualTestOutput& out);

} // namespace benderlab::cli
