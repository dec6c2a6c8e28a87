#include "png_canvas.hpp"

#include <plplot/plplot.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace benderlab::cli {
namespace {

// Whether the file is a whole PNG: its signature first and its IEND chunk (length 0, "IEND", CRC
// AE 42 60 82) last. PLplot's cairo driver reports no write error, so a full disk would otherwise
// leave a cut-off picture under the final name.
bool is_complete_png(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::array<char, 8> head{};
  in.read(head.data(), head.size());
  constexpr std::array<unsigned char, 8> signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (!in || !std::equal(head.begin(), head.end(), signature.begin(),
                         [](char a, unsigned char b) { return static_cast<unsigned char>(a) == b; }))
    return false;
  std::array<char, 12> tail{};
  in.seekg(-static_cast<std::streamoff>(tail.size()), std::ios::end);
  in.read(tail.data(), tail.size());
  constexpr std::array<unsigned char, 12> iend{0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  return in && std::equal(tail.begin(), tail.end(), iend.begin(),
                          [](char a, unsigned char b) { return static_cast<unsigned char>(a) == b; });
}

} // namespace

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
  if (!is_complete_png(partial)) {
    std::filesystem::remove(partial, ec);
    throw std::runtime_error("could not write plot " + png.string() + " (the picture came out incomplete: disk full?)");
  }
  std::filesystem::rename(partial, png, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    throw std::runtime_error("could not write plot " + png.string() + ": " + ec.message());
  }
}

} // namespace benderlab::cli
