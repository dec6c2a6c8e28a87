#include "trace_input.hpp"

#include "cli_checks.hpp"

#include "benderlab/signal/io/shot.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string_view>

namespace benderlab::cli {
namespace {

char single_character(const std::string& text, const char* option) {
  if (text == "tab" || text == "\\t") return '\t';
  if (text == "space") return ' ';
  if (text.size() != 1) throw std::invalid_argument(std::string(option) + " needs one character, got '" + text + "'");
  return text[0];
}

std::string resolve(const signal::Trace& trace, const std::string& wanted, const char* role) {
  if (trace.has_channel(wanted)) return wanted;
  const bool digits = !wanted.empty() && std::all_of(wanted.begin(), wanted.end(), [](unsigned char c) {
    return std::isdigit(c) != 0;
  });
  if (digits) {
    const std::size_t position = std::stoul(wanted);
    if (position >= 1 && position <= trace.channels().size()) return trace.channel(position - 1).name;
  }
  std::string present;
  for (const auto& c : trace.channels()) present += (present.empty() ? "" : ", ") + c.name;
  throw std::runtime_error(trace.source().file + ": no " + role + " channel '" + wanted +
                           "' (channels: " + present + "; give --" + role + " NAME or a 1-based position)");
}

bool is_scope_file(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".csv" || ext == ".txt" || ext == ".tsv" || ext == ".dat";
}

// Natural order: runs of digits compare as numbers, so shot2.csv comes before shot10.csv.
bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
    const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
    if (da && db) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      const std::string_view na = std::string_view(a).substr(i, ie - i), nb = std::string_view(b).substr(j, je - j);
      const auto strip = [](std::string_view v) { return v.substr(std::min(v.find_first_not_of('0'), v.size())); };
      const std::string_view sa = strip(na), sb = strip(nb);
      if (sa.size() != sb.size()) return sa.size() < sb.size();
      if (sa != sb) return sa < sb;
      i = ie, j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

} // namespace

void TraceInput::add_options(CLI::App& app) {
  app.add_option("--vendor", vendor_choice,
                 "Force a layout: tektronix, tektronix-tds, tektronix-mso, keysight, rigol, siglent, "
                 "picoscope, generic (default: detected from the content)");
  app.add_option("--delimiter", delimiter, "Field separator: ',' ';' tab or space (default: sniffed)");
  app.add_option("--decimal", decimal, "Decimal mark: '.' or ',' (default: sniffed)");
  auto* h = app.add_flag("--header", header, "Generic tables: the first row names the columns");
  app.add_flag("--no-header", no_header, "Generic tables: there is no header row")->excludes(h);
  app.add_option("--time-column", time_column,
                 "Generic tables: 0-based column of the time, -1 for none (then give --dt)");
  app.add_option("--dt", dt_s, "Generic tables without a time column: sampling interval (s)")
      ->check(plausible(sampling_interval_range));
  app.add_option("--time-unit", time_unit, "Generic tables: unit of the time column: s, ms, us, ns");
  app.add_option("--input", input_channel, "Transmitter channel: name or 1-based position")
      ->capture_default_str();
  app.add_option("--output", output_channel, "Receiver channel: name or 1-based position")
      ->capture_default_str();
}

signal::io::ReadOptions TraceInput::options() const {
  signal::io::ReadOptions o;
  if (!vendor_choice.empty()) o.vendor = vendor_choice;
  if (!delimiter.empty()) o.delimiter = single_character(delimiter, "--delimiter");
  if (!decimal.empty()) o.decimal_mark = single_character(decimal, "--decimal");
  if (header) o.has_header = true;
  if (no_header) o.has_header = false;
  if (time_column) o.time_column = *time_column;
  if (dt_s) o.dt_s = *dt_s;
  if (!time_unit.empty()) o.time_unit = time_unit;
  return o;
}

std::string TraceInput::resolve_input(const signal::Trace& trace) const {
  return resolve(trace, input_channel, "input");
}

std::string TraceInput::resolve_output(const signal::Trace& trace) const {
  return resolve(trace, output_channel, "output");
}

ShotList collect_shots(const std::vector<std::string>& paths) {
  std::vector<std::filesystem::path> files;
  ShotList list;
  for (const auto& name : paths) {
    const std::filesystem::path p(name);
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> found;
      for (const auto& entry : std::filesystem::recursive_directory_iterator(p))
        if (entry.is_regular_file() && is_scope_file(entry.path())) found.push_back(entry.path());
      std::sort(found.begin(), found.end(),
                [](const auto& x, const auto& y) { return natural_less(x.string(), y.string()); });
      files.insert(files.end(), found.begin(), found.end());
    } else if (std::filesystem::exists(p)) {
      files.push_back(p);
    } else {
      list.missing.push_back(name);
    }
  }
  list.shots = signal::io::group_shots(std::move(files));
  return list;
}

std::string shot_name(const std::vector<std::filesystem::path>& files) {
  std::string name;
  for (const auto& f : files) name += (name.empty() ? "" : "+") + f.string();
  return name;
}

} // namespace benderlab::cli
