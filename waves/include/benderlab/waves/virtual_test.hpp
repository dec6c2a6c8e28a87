#pragma once
// The virtual bender test as one measurement (issue 21, item 9): plan -> run -> analyse into one
// result. From a plan (a specimen's or a lattice's, below): a probe run when no speed is known,
// the reported run (and the same at half amplitude, for the linearity check), every receiver by
// every time-domain picker with their arrival fits, the dispersion analysis of the receiver field
// when the receivers are equally spaced slabs, and one headline: Vs and G0 with a 95 % interval
// and the flags that qualify it. SI units. Method and measurements: docs/virtual-bender-test.md.

#include "benderlab/dem/system.hpp"
#include "benderlab/waves/bender_test.hpp"
#include "benderlab/waves/dispersion.hpp"
#include "benderlab/waves/elastic_network.hpp"
#include "benderlab/waves/lattice_bender_test.hpp"
#include "benderlab/waves/specimen_bender_test.hpp"
#include "benderlab/waves/specimen_density.hpp"
#include "benderlab/waves/virtual_shot_analysis.hpp"

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace benderlab::waves {

struct VirtualTestPlan {
  dem::SceneState<2> state;
  dem::SystemSettings system;
  BenderTestSettings test;
  double travel_length_m = 0.0;      // transmitter to the top ("output") receiver
  double slab_spacing_m = 0.0;       // > 0: the receivers, in order, are slabs this far apart
  double picker_record_s = 0.0;      // > 0: the time-domain pickers see the record up to this time only
  double cutoff_frequency_hz = 0.0;  // of one sphere on its contact spring, sqrt(kn / m) / pi
  SpecimenDensity density;           // dry (skeleton) density gives G0, saturated G0 the bulk one
  // The frozen network's static shear modulus (elastic_network.hpp), when the specimen has no
  // side walls: the long-wave limit the dispersion should approach, and a first speed.
  std::optional<ElasticProbeResult> static_probe;
  // The same with the contacts at their friction cap sliding (NetworkOptions::slide_at_cap): the
  // lower bound of the pair; and how many contacts are at the cap, of how many.
  std::optional<ElasticProbeResult> static_probe_sliding;
  std::size_t capped_contacts = 0;
  std::size_t contacts = 0;
  // When set, the pulse and the record can be set from a shear-wave speed (m/s): the given one,
  // else the static probe's sqrt(G / rho), else a probe run with the plan's pulse. Returns the end
  // of a note "pulse set from <source> <speed> m/s<...>" on what it chose.
  std::function<std::string(BenderTestSettings& test, double vs_m_s)> retune;
};

struct VirtualTestOptions {
  std::optional<double> vs_estimate_m_s; // sets the pulse instead of a probe run
  bool linearity_check = true;           // one more run at half the amplitude
  DispersionSettings dispersion;
};

// Headline flags (each also explained in the notes).
inline constexpr const char* flag_no_dispersion = "headline_from_time_domain";   // no long-wave fit: Vs is the arrival-fit median
inline constexpr const char* flag_nonlinear = "nonlinear_response";              // linearity error > 0.1
inline constexpr const char* flag_scattering = "plane_wave_misfit_above_0.3";    // mean misfit of the fitted frequencies
inline constexpr const char* flag_few_points = "long_wave_fit_below_5_points";
// The fit's 95 % interval of a1 (k^2 = a1 w^2 ...) reaches 0: Vs0 has no upper bound.
inline constexpr const char* flag_unbounded = "long_wave_interval_unbounded";
// A shear test's Vs0 is more than 20 % from the frozen network's static sqrt(G / rho), which the
// long-wave limit should equal: the fit extrapolated beyond what the record measured.
inline constexpr const char* flag_static_disagrees = "static_probe_disagrees_above_20_percent";
// A receiver moved more than 20 times the pulse's amplitude: not a small wave, but a rearrangement
// (a contact that slipped or a rod that snapped over) in one run of a DEM pair and not the other.
inline constexpr const char* flag_event = "response_above_20x_input";

struct Headline {
  bool found = false;
  double vs_m_s = std::numeric_limits<double>::quiet_NaN();
  double vs_ci95_low_m_s = std::numeric_limits<double>::quiet_NaN();
  double vs_ci95_high_m_s = std::numeric_limits<double>::quiet_NaN();
  double g0_pa = std::numeric_limits<double>::quiet_NaN();           // dry density x Vs^2
  double g0_ci95_low_pa = std::numeric_limits<double>::quiet_NaN();
  double g0_ci95_high_pa = std::numeric_limits<double>::quiet_NaN();
  double g0_saturated_pa = std::numeric_limits<double>::quiet_NaN(); // saturated density x Vs^2
  std::string method;
  std::vector<std::string> flags;
};

struct VirtualTestResult {
  BenderTestSettings test;                    // as run (the pulse after the retune)
  VirtualShot shot;
  std::optional<VirtualShot> half_amplitude;  // the linearity check's run
  VirtualShotAnalysis time_domain;
  std::optional<DispersionAnalysis> dispersion;
  double linearity_error = std::numeric_limits<double>::quiet_NaN();
  Headline headline;
  std::vector<std::string> notes;             // the workflow's choices, in order
  int runs = 0;                               // DEM runs of the reported test (pulses and quiet run)
  double wall_time_s = 0.0;                   // of those runs
};

// Called with a stage name ("probe run", "virtual bender test") and the part of it done, [0, 1].
using TestProgress = std::function<void(const std::string& stage, double fraction_done)>;

// Throws what run_bender_test throws, and std::runtime_error when the probe run finds no arrival.
VirtualTestResult run_virtual_test(const VirtualTestPlan& plan, const VirtualTestOptions& options = {},
                                   const TestProgress& progress = {});

// The plan of a virtual bender test on a clay specimen (specimen_bender_test.hpp) with its
// densities; the retune is tune_pulse with the settings' L/lambda, record and cut-off cap. A
// laterally periodic specimen gets the static probe (unless `static_probe` is false), held at the
// driven rods and at the rods within the transmitter gap of the top wall; between side walls a
// simple shear would push rods into the walls, so a walled specimen gets none.
VirtualTestPlan specimen_test_plan(const dem::System<2>& specimen, const dem::SystemSettings& system,
                                   const SpecimenBenderSettings& settings, double fluid_density_kg_m3,
                                   bool static_probe = true);

// The plan of a lattice's test (lattice_bender_test.hpp): no retune (its pulse is set from the
// analytic speed), density the lattice's (no voids: solid = dry, no pore fluid), the static probe
// held at the lowest and highest rows. The record is
// eight times the lattice plan's, for the dispersion's frequency resolution (the echoes from the top
// are part of its field); the pickers see the lattice plan's record, which ends before the echo.
VirtualTestPlan lattice_test_plan(const LatticeBenderPlan& lattice, const dem::SystemSettings& system);

// The headline of independently prepared replicates of one material state (at least two): the
// mean of their Vs, G0 and saturated G0, each with the Student-t 95 % interval of the mean (n - 1
// degrees of freedom): the specimen-to-specimen spread, which one record's interval does not hold;
// the flags of any replicate, once each. Throws std::invalid_argument for fewer than two, or one
// without a headline.
Headline replicate_headline(const std::vector<Headline>& replicates);

// How far the top receiver is from a linear response: the same test at half the amplitude, its
// output doubled, against the full one (max difference over max |output|). A linear (elastic,
// non-chaotic) specimen gives ~0; contacts that open, slide or rattle, and runs whose tiny
// differences grow, give O(1).
double linearity_error(const VirtualShot& full, const VirtualShot& half);

// The shot with its record cut at a time (the samples at or before it): what the pickers see
// when the plan has a picker record.
VirtualShot record_until(const VirtualShot& shot, double time_s);

// The receiver field of a shot whose receivers are equally spaced slabs, for analyse_dispersion.
PlaneWaveField plane_wave_field(const VirtualShot& shot, const std::vector<Receiver>& receivers, double slab_spacing_m);

} // namespace benderlab::waves
