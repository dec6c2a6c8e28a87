#pragma once
// A virtual bender test on a four-wall clay specimen (waves/specimen_bender_test.hpp), as the
// report of virtual_test_report.hpp takes it, with the conventions spelled out in its notes.
#include "virtual_test_report.hpp"

#include "benderlab/waves/specimen_bender_test.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace benderlab::cli {

// A specimen straight from a loading stage still moves: a tiny pulse then only seeds the
// divergence of two chaotic runs. The thesis' relaxation (walls fixed, 3.16e-9 kg/s, until the
// kinetic energy is < 1e-5 of the elastic one, at most `max_steps`: a few minutes by default)
// brings it to rest first. Returns what it did (also printed on stderr), for the notes.
std::string relax_for_test(dem::System<2>& specimen, std::uint64_t max_steps = 2'000'000);

// `fluid_density_kg_m3`: the pore fluid's, for the saturated G0 (0: none given). `permittivity`:
// its relative permittivity, for the thesis' effective-density factor (eq. 4.11); none to leave it
// out. `static_probe`: run the static shear probe on a laterally periodic specimen (a walled one
// gets none).
VirtualTestSpec specimen_test_spec(const std::string& title, const dem::System<2>& specimen,
                                   const dem::SystemSettings& system, const waves::SpecimenBenderSettings& settings,
                                   double fluid_density_kg_m3, std::optional<double> permittivity = std::nullopt,
                                   bool static_probe = true);

// DIR/configuration.png of the specimen as tested (mechanical contacts as open circles,
// electro-chemical interactions as crosses: thesis Figure 4.11a-d) and DIR/force_chains.png
// (Figure 4.11e-f); returns their paths, for VirtualTestSpec::pictures.
std::vector<std::filesystem::path> write_tested_configuration(const dem::System<2>& specimen, const std::string& title,
                                                              const std::string& dir);

// The options of SpecimenBenderSettings on a subcommand (defaults shown in --help), returned so that
// a subcommand can refuse them where they do not apply.
std::vector<CLI::Option*> add_specimen_test_options(CLI::App& sub, waves::SpecimenBenderSettings& settings);

} // namespace benderlab::cli
