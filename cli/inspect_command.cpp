// benderlab inspect FILE: what the readers understood of a scope file.
#include "analysis_report.hpp"
#include "json_text.hpp"
#include "command.hpp"
#include "trace_input.hpp"

#include "benderlab/signal/io/scope_reader.hpp"
#include "benderlab/signal/io/shot.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace benderlab::cli {
namespace {

struct InspectArgs {
  std::vector<std::string> files;
  bool json = false;
  TraceInput input;
};

int run_inspect(const InspectArgs& a) {
  const signal::Trace t = signal::io::read_shot({a.files.begin(), a.files.end()}, a.input.options());
  nlohmann::json channels = nlohmann::json::array();
  for (const auto& c : t.channels())
    channels.push_back({{"name", c.name}, {"unit", c.unit}, {"first", c.values.front()}, {"last", c.values.back()}});
  const auto& src = t.source();
  nlohmann::json doc = {{"vendor", src.vendor}, {"model", src.model}, {"file", src.file},
                        {"n", t.size()},        {"dt", t.dt()},       {"t0", t.t0()},
                        {"trigger_time_s", src.trigger_time_s ? nlohmann::json(*src.trigger_time_s) : nlohmann::json()},
                        {"channels", channels}, {"assumptions", src.assumptions}};
  if (a.json) {
    std::cout << json_text(doc) << "\n";
    return 0;
  }
  fmt::print("{}: {}{}, {} samples, dt {:.6g} s ({:.6g} Hz), t0 {:.6g} s\n", src.file, src.vendor,
             src.model.empty() ? "" : " " + src.model, t.size(), t.dt(), t.sampling_rate_hz(), t.t0());
  for (const auto& c : t.channels())
    fmt::print("  channel '{}' [{}]: first {:.6g}, last {:.6g}\n", c.name, c.unit, c.values.front(), c.values.back());
  for (const auto& guess : src.assumptions)
    fmt::print("  warning: {} (the file does not state it; --time-unit, --dt or --vendor do)\n", guess);
  return 0;
}

} // namespace

Command inspect_command() {
  return {"inspect", "Show what the readers understood of a scope file (layout, time base, channels)",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<InspectArgs>();
            sub.add_option("files", a->files, "The scope file (or a Tektronix CH1/CH2 pair)")->required()->check(CLI::ExistingFile);
            sub.add_flag("--json", a->json, "Print one JSON object on stdout");
            a->input.add_options(sub);
            return [a] { return run_inspect(*a); };
          }};
}

} // namespace benderlab::cli
