#include "shot_plot.hpp"

#include "png_canvas.hpp"

#include <plplot/plplot.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace benderlab::cli {
namespace {

// PLplot colour-map-0 slots used here (set explicitly: the default map draws white on white).
enum Colour : PLINT { white = 0, black = 1, grey = 2, blue = 3, red = 4, first_pick = 5 };
constexpr int pick_colours = 8;

void set_palette() {
  plscol0(white, 255, 255, 255);
  plscol0(black, 0, 0, 0);
  plscol0(grey, 170, 170, 170);
  plscol0(blue, 31, 119, 180);
  plscol0(red, 214, 39, 40);
  const int picks[pick_colours][3] = {{44, 160, 44},  {148, 103, 189}, {140, 86, 75},
                                      {227, 119, 194}, {127, 127, 127}, {188, 189, 34},
                                      {23, 190, 207},  {255, 127, 14}};
  for (int i = 0; i < pick_colours; ++i) plscol0(first_pick + i, picks[i][0], picks[i][1], picks[i][2]);
}

std::vector<double> times_ms(const signal::Trace& t) {
  std::vector<double> ms(t.size());
  for (std::size_t i = 0; i < ms.size(); ++i) ms[i] = 1e3 * t.time(i);
  return ms;
}

// Time span worth looking at, in ms: from a little before the earliest mark to a little after
// the latest (long records are mostly quiet tail), clipped to the record.
std::pair<double, double> time_span_ms(const ShotPlot& p) {
  const double start = 1e3 * p.raw->t0(), end = 1e3 * (p.raw->t0() + p.raw->duration());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& m : p.picks)
    for (double t : {m.input_time_s, m.output_time_s})
      if (std::isfinite(t)) lo = std::min(lo, 1e3 * t), hi = std::max(hi, 1e3 * t);
  if (!std::isfinite(lo)) return {start, end};
  const double margin = std::max(0.5 * (hi - lo), 0.05 * (end - start));
  return {std::max(start, lo - margin), std::min(end, hi + 2.0 * margin)};
}

void draw_panel(const ShotPlot& p, const std::string& channel, bool is_input) {
  const auto& raw = p.raw->channel(channel);
  const auto& done = p.processed->channel(channel);
  const auto t_raw = times_ms(*p.raw), t_done = times_ms(*p.processed);
  auto [lo, hi] = std::minmax_element(raw.values.begin(), raw.values.end());
  double ymin = *lo, ymax = *hi;
  for (double v : done.values) ymin = std::min(ymin, v), ymax = std::max(ymax, v);
  const double pad = 0.05 * std::max(ymax - ymin, 1e-300);
  const auto [t_from, t_to] = time_span_ms(p);
  pladv(0);
  plvpor(0.08, 0.72, 0.14, 0.88);
  plwind(t_from, t_to, ymin - pad, ymax + pad);
  plcol0(black);
  plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  const std::string what = is_input ? "transmitter (input): " + p.title : std::string("receiver (output)");
  pllab("time (ms)", (channel + " (" + raw.unit + ")").c_str(), what.c_str());
  plcol0(grey);
  plline(static_cast<PLINT>(t_raw.size()), t_raw.data(), raw.values.data());
  plcol0(is_input ? blue : red);
  plline(static_cast<PLINT>(t_done.size()), t_done.data(), done.values.data());
  for (std::size_t i = 0; i < p.picks.size(); ++i) {
    const double t = is_input ? p.picks[i].input_time_s : p.picks[i].output_time_s;
    if (!std::isfinite(t)) continue;
    plcol0(first_pick + static_cast<PLINT>(i % pick_colours));
    const double x[2] = {1e3 * t, 1e3 * t}, y[2] = {ymin - pad, ymax + pad};
    plline(2, x, y);
  }
}

void draw_legend(const ShotPlot& p) {
  const auto n = static_cast<PLINT>(p.picks.size() + 2);
  std::vector<PLINT> opts(static_cast<std::size_t>(n), PL_LEGEND_LINE), colours, styles(opts.size(), 1);
  std::vector<PLFLT> widths(opts.size(), 1.0);
  std::vector<std::string> labels{"raw", "processed"};
  colours = {grey, red};
  for (std::size_t i = 0; i < p.picks.size(); ++i) {
    labels.push_back(p.picks[i].label);
    colours.push_back(first_pick + static_cast<PLINT>(i % pick_colours));
  }
  std::vector<const char*> texts;
  for (const auto& l : labels) texts.push_back(l.c_str());
  std::vector<PLINT> text_colours(opts.size(), black);
  PLFLT width = 0, height = 0;
  pllegend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.01, 0.0, 0.06, white, black, 1, 0, 0,
           n, opts.data(), 1.0, 0.6, 1.5, 0.0,
           text_colours.data(), texts.data(), nullptr, nullptr, nullptr, nullptr,
           colours.data(), styles.data(), widths.data(), nullptr, nullptr, nullptr, nullptr);
}

} // namespace

void write_shot_plot(const ShotPlot& p, const std::filesystem::path& png) {
  render_png(png, {1200, 800, 2}, set_palette, [&] {
    plschr(0.0, 0.8);
    draw_panel(p, p.input_channel, true);
    draw_panel(p, p.output_channel, false);
    draw_legend(p);
  });
}

} // namespace benderlab::cli
