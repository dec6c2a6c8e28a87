// benderlab filter FILE... --out OUT.csv: the processed trace (base line, Butterworth filter on
// every channel) written as a CSV that `benderlab analyse` and `inspect` read back.
#include "command.hpp"
#include "json_text.hpp"
#include "processing_options.hpp"
#include "trace_input.hpp"

#include "benderlab/signal/io/shot.hpp"
#include "benderlab/signal/io/trace_csv_writer.hpp"

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace benderlab::cli {
namespace {

struct FilterArgs {
  std::vector<std::string> files;
  std::string out;
  bool json = false;
  TraceInput input;
  ProcessingOptions processing;
};

int run_filter(const FilterArgs& a) {
  const signal::Trace raw = signal::io::read_shot({a.files.begin(), a.files.end()}, a.input.options());
  const std::string reference = a.input.resolve_input(raw);
  const signal::ProcessingSettings settings = a.processing.settings(raw, reference);
  const signal::ProcessedTrace done =
      signal::process_trace(raw, settings, a.processing.drive_frequency_hz(raw, reference));
  signal::io::write_trace_csv(done.trace, a.out);
  if (a.json) {
    std::cout << json_text(nlohmann::json{{"file", raw.source().file}, {"out", a.out}, {"samples", done.trace.size()},
                                {"notes", done.notes}, {"flags", done.flags}})
              << "\n";
  } else {
    std::cout << "wrote " << a.out << " (" << done.trace.size() << " samples, "
              << done.trace.channels().size() << " channels)\n";
    for (const auto& n : done.notes) std::cout << "  " << n << "\n";
  }
  return 0;
}

} // namespace

Command filter_command() {
  return {"filter", "Write the processed (base-line corrected, filtered) trace of a scope file as CSV",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<FilterArgs>();
            sub.add_option("files", a->files, "The scope file (or a Tektronix CH1/CH2 pair)")->required()->check(CLI::ExistingFile);
            sub.add_option("--out", a->out, "Output CSV path")->required();
            sub.add_flag("--json", a->json, "Print one JSON object on stdout");
            a->input.add_options(sub);
            a->processing.add_options(sub);
            return [a] { return run_filter(*a); };
          }};
}

} // namespace benderlab::cli
