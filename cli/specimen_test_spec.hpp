#pragma once
// A virtual bender test on a four-wall clay specimen (waves/specimen_bender_test.hpp), as the
// report of virtual_test_report.hpp takes it, with the conventions spelled out in its notes.
#include "virtual_test_report.hpp"

#include "benderlab/waves/specimen_bender_test.hpp"

#include <CLI/CLI.hpp>

namespace benderlab::cli {

// A specimen straight from a loading stage still moves: a tiny pulse then only seeds the
// divergence of two chaotic runs. The thesis' relaxation (walls fixed, 3.16e-9 kg/s, until the
// kinetic energy is < 1e-5 of the elastic one) brings it to rest first; prints what it did on stderr.
void relax_for_test(dem::System<2>& specimen);

VirtualTestSpec specimen_test_spec(const std::string& title, const dem::System<2>& specimen,
                                   const dem::SystemSettings& system, const waves::SpecimenBenderSettings& settings);

// The options of SpecimenBenderSettings on a subcommand (defaults shown in --help).
void add_specimen_test_options(CLI::App& sub, waves::SpecimenBenderSettings& settings);

} // namespace benderlab::cli
