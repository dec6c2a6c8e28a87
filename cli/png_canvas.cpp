#include "png_canvas.hpp"

#include <plplot/plplot.h>

#include <stdexcept>
#include <system_error>

namespace benderlab::cli {

void render_png(const std::filesystem::path& png, CanvasSize size, const std::function<void()>& set_colours,
                const std::function<void()>& draw) {
  const auto partial = std::filesystem::path(png).concat(".partial");
  plsdev("pngcairo");
  plsfnam(partial.c_str());
  plspage(0.0, 0.0, size.width_px, size.height_px, 0, 0);
  set_colours();
  plssub(1, size.subpages_y);
  plinit();
  draw();
  plend();
  std::error_code ec;
  std::filesystem::rename(partial, png, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    throw std::runtime_error("could not write plot " + png.string());
  }
}

} // namespace benderlab::cli
