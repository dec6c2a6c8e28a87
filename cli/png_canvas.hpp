#pragma once
// One PLplot PNG (cairo driver): the device is set up, `draw` paints, and the file appears under
// its final name only once it is complete (written as NAME.partial, then renamed), so a failed
// plot never leaves a half-written picture.
#include <filesystem>
#include <functional>

namespace benderlab::cli {

struct CanvasSize {
  int width_px;
  int height_px;
  int subpages_y = 1; // panels stacked vertically
};

// `set_colours` runs before plinit (colour map 0, including the background at index 0);
// throws std::runtime_error naming the file when it cannot be written.
void render_png(const std::filesystem::path& png, CanvasSize size, const std::function<void()>& set_colours,
                const std::function<void()>& draw);

} // namespace benderlab::cli
