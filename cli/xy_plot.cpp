#include "xy_plot.hpp"

#include "png_canvas.hpp"

#include <plplot/plplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace benderlab::cli {
namespace {

constexpr int palette_size = 8;
constexpr PLINT white = 0, black = 1, first_colour = 2;

void set_palette() {
  plscol0(white, 255, 255, 255);
  plscol0(black, 0, 0, 0);
  const int colours[palette_size][3] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44},  {148, 103, 189},
                                        {255, 127, 14}, {140, 86, 75}, {23, 190, 207}, {188, 189, 34}};
  for (int i = 0; i < palette_size; ++i) plscol0(first_colour + i, colours[i][0], colours[i][1], colours[i][2]);
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  void pad() {
    if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
    const double margin = hi > lo ? 0.05 * (hi - lo) : std::max(1.0, std::abs(lo)) * 0.05;
    lo -= margin, hi += margin;
  }
};

void draw_legend(const XyPlot& p) {
  const auto n = static_cast<PLINT>(p.series.size());
  std::vector<PLINT> opts, colours, text_colours(p.series.size(), black), styles(p.series.size(), 1), symbol_numbers(p.series.size(), 1);
  std::vector<PLFLT> widths(p.series.size(), 1.0), scales(p.series.size(), 1.0);
  std::vector<const char*> texts, symbols;
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    opts.push_back(p.series[i].markers ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE);
    colours.push_back(first_colour + static_cast<PLINT>(i % palette_size));
    texts.push_back(p.series[i].label.c_str());
    symbols.push_back("#(728)");
  }
  PLFLT width = 0, height = 0;
  pllegend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE,
           0.01, 0.0, 0.06, white, black, 1, 0, 0, n, opts.data(), 1.0, 0.6, 1.5, 0.0, text_colours.data(),
           texts.data(), nullptr, nullptr, nullptr, nullptr, colours.data(), styles.data(), widths.data(),
           colours.data(), scales.data(), symbol_numbers.data(), symbols.data());
}

} // namespace

void write_xy_plot(const XyPlot& p, const std::filesystem::path& png) {
  Range x, y;
  for (const auto& s : p.series) {
    for (double v : s.x) x.add(v);
    for (double v : s.y) y.add(v);
  }
  x.pad(), y.pad();
  render_png(png, {1100, 650}, set_palette, [&] {
    plschr(0.0, 0.85);
    pladv(0);
    plvpor(0.09, 0.68, 0.12, 0.9);
    plwind(x.lo, x.hi, y.lo, y.hi);
    plcol0(black);
    plbox("bcnstg", 0.0, 0, "bcnstvg", 0.0, 0);
    pllab(p.x_label.c_str(), p.y_label.c_str(), p.title.c_str());
    for (std::size_t i = 0; i < p.series.size(); ++i) {
      const auto& s = p.series[i];
      plcol0(first_colour + static_cast<PLINT>(i % palette_size));
      const auto n = static_cast<PLINT>(std::min(s.x.size(), s.y.size()));
      if (s.markers) plstring(n, s.x.data(), s.y.data(), "#(728)");
      else plline(n, s.x.data(), s.y.data());
    }
    draw_legend(p);
  });
}

} // namespace benderlab::cli
