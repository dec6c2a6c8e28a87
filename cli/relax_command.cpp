// benderlab relax SNAPSHOT.h5 --output RELAXED.h5: brings a specimen to rest with the thesis'
// relaxation (walls fixed, 3.16e-9 kg/s, until the kinetic energy is below 1e-5 of the elastic
// one) and writes it, e.g. a compression's load end as the specimen of a virtual bender test
// (experiments/wave_specimens/). A virtual test relaxes its specimen first; one relaxed here
// starts at rest.
#include "command.hpp"
#include "json_text.hpp"
#include "specimen_test_spec.hpp"

#include "benderlab/dem/snapshot.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace benderlab::cli {
namespace {

struct RelaxArgs {
  std::string snapshot;
  std::string output;
  bool json = false;
  std::uint64_t max_steps = 10'000'000;
};

int run_relax(const RelaxArgs& a) {
  if (dem::snapshot_dimension(a.snapshot) != 2)
    throw UsageError("relax: " + a.snapshot + " holds a 3-D run; relax takes a pseudo-2-D specimen");
  if (std::filesystem::exists(a.output) && std::filesystem::equivalent(a.snapshot, a.output))
    throw UsageError("relax: --output " + a.output + " is the snapshot read; give another file");
  const dem::Snapshot<2> s = dem::read_snapshot<2>(a.snapshot);
  dem::System<2> specimen(s.state, s.settings);
  const std::uint64_t before = specimen.step_count();
  const std::string what = relax_for_test(specimen, a.max_steps);
  dem::write_snapshot(a.output, specimen, s.settings);
  if (a.json) {
    std::cout << json_text(nlohmann::ordered_json{{"snapshot", a.snapshot},
                                        {"output", a.output},
                                        {"steps", specimen.step_count() - before},
                                        {"relaxation", what}})
              << "\n";
  } else {
    fmt::print("wrote {}\n", a.output);
  }
  return 0;
}

} // namespace

Command relax_command() {
  return {"relax", "Relax a specimen snapshot (walls fixed, thesis criterion) and write it",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<RelaxArgs>();
            sub.add_option("snapshot", a->snapshot, "Pseudo-2-D specimen snapshot (HDF5), e.g. from compress")
                ->required()->check(CLI::ExistingFile);
            sub.add_option("--output", a->output, "The relaxed specimen's snapshot (HDF5)")->required();
            sub.add_flag("--json", a->json, "Print one JSON object on stdout");
            sub.add_option("--max-steps", a->max_steps,
                           "Stop there if the criterion is not met (tall columns relax slowly: 1e6 steps for a 300 um one)")
                ->capture_default_str()->check(CLI::PositiveNumber);
            return [a] { return run_relax(*a); };
          }};
}

} // namespace benderlab::cli
