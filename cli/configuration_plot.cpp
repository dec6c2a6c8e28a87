#include "configuration_plot.hpp"

#include "png_canvas.hpp"

#include "benderlab/dem/measurements.hpp"

#include <plplot/plplot.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace benderlab::cli {
namespace {

constexpr PLINT white = 0, black = 1, positive = 2, negative = 3, neutral = 4, contact = 5, long_range = 6,
                unloaded = 7, loaded_long_range = 8;
constexpr double micrometre = 1e6; // metres to the plot's unit

void set_colours() {
  plscol0(white, 255, 255, 255);
  plscol0(black, 0, 0, 0);
  plscol0(positive, 214, 39, 40);
  plscol0(negative, 31, 119, 180);
  plscol0(neutral, 127, 127, 127);
  plscol0(contact, 0, 0, 0);
  plscol0(long_range, 44, 160, 44);
  plscol0(unloaded, 200, 200, 200);
  plscol0(loaded_long_range, 110, 110, 110);
}

struct Frame {
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, z_lo = x_lo, z_hi = -x_lo;
};

Frame frame_of(const dem::Particles<2>& p) {
  Frame f;
  for (std::size_t i = 0; i < p.size(); ++i) {
    f.x_lo = std::min(f.x_lo, p.position[i].x() - p.radius[i]);
    f.x_hi = std::max(f.x_hi, p.position[i].x() + p.radius[i]);
    f.z_lo = std::min(f.z_lo, p.position[i].y() - p.radius[i]);
    f.z_hi = std::max(f.z_hi, p.position[i].y() + p.radius[i]);
  }
  const double margin = 0.03 * std::max(f.x_hi - f.x_lo, f.z_hi - f.z_lo);
  f.x_lo -= margin, f.x_hi += margin, f.z_lo -= margin, f.z_hi += margin;
  return f;
}

// Walls along x or z: the frame grows to hold them (walls at an angle are left out).
void include_walls(const std::vector<dem::Wall<2>>& walls, Frame& f) {
  for (const auto& w : walls) {
    if (std::abs(w.normal.y()) == 1.0) {
      const double z = w.offset_m / w.normal.y();
      f.z_lo = std::min(f.z_lo, z), f.z_hi = std::max(f.z_hi, z);
    } else if (std::abs(w.normal.x()) == 1.0) {
      const double x = w.offset_m / w.normal.x();
      f.x_lo = std::min(f.x_lo, x), f.x_hi = std::max(f.x_hi, x);
    }
  }
}

void draw_walls(const std::vector<dem::Wall<2>>& walls, const Frame& f) {
  plcol0(black);
  plwidth(2.0);
  for (const auto& w : walls) {
    if (std::abs(w.normal.y()) == 1.0) {
      const double z = micrometre * w.offset_m / w.normal.y();
      pljoin(micrometre * f.x_lo, z, micrometre * f.x_hi, z);
    } else if (std::abs(w.normal.x()) == 1.0) {
      const double x = micrometre * w.offset_m / w.normal.x();
      pljoin(x, micrometre * f.z_lo, x, micrometre * f.z_hi);
    }
  }
  plwidth(1.0);
}

void draw_interactions(const std::vector<dem::Interaction<2>>& found, dem::InteractionKind kind, PLINT colour,
                       PLINT symbol) {
  std::vector<PLFLT> x, z;
  for (const auto& i : found) {
    if (i.kind != kind) continue;
    x.push_back(micrometre * i.point_m.x());
    z.push_back(micrometre * i.point_m.y());
  }
  plcol0(colour);
  plssym(0.0, 0.6);
  plpoin(static_cast<PLINT>(x.size()), x.data(), z.data(), symbol);
}

// The frame around the packing and its walls, axes in micrometres at the packing's aspect.
void draw_axes(const Frame& f, const std::string& title) {
  plschr(0.0, 0.8);
  pladv(0);
  const double aspect = (f.z_hi - f.z_lo) / (f.x_hi - f.x_lo);
  plvpas(0.1, 0.95, 0.1, 0.9, aspect);
  plwind(micrometre * f.x_lo, micrometre * f.x_hi, micrometre * f.z_lo, micrometre * f.z_hi);
  plcol0(black);
  plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  pllab("x (um)", "z (um)", title.c_str());
}

// Centred under the frame: from its left edge the key ran off the page of a tall specimen.
void draw_key(const char* key) {
  plcol0(black);
  plmtex("b", 5.0, 0.5, 0.5, key);
}

Frame frame_with_walls(const dem::System<2>& system) {
  Frame f = frame_of(system.particles());
  include_walls(system.walls(), f);
  return f;
}

} // namespace

void write_configuration_plot(const dem::System<2>& system, const std::string& title,
                              const std::filesystem::path& png) {
  const dem::Particles<2>& p = system.particles();
  const Frame f = frame_with_walls(system);
  const auto found = dem::interactions(system);
  render_png(png, {1000, 1000}, set_colours, [&] {
    draw_axes(f, title);
    for (std::size_t i = 0; i < p.size(); ++i) {
      plcol0(p.charge[i] > 0 ? positive : p.charge[i] < 0 ? negative : neutral);
      const double r = micrometre * p.radius[i];
      plarc(micrometre * p.position[i].x(), micrometre * p.position[i].y(), r, r, 0.0, 360.0, 0.0, false);
    }
    draw_walls(system.walls(), f);
    draw_interactions(found, dem::InteractionKind::mechanical, contact, 4);    // open circle
    draw_interactions(found, dem::InteractionKind::long_range, long_range, 5); // cross
    draw_key("o mechanical contact   x electro-chemical interaction   red + / blue - spheres");
  });
}

void write_force_chain_plot(const dem::System<2>& system, const std::string& title, const std::filesystem::path& png) {
  const dem::Particles<2>& p = system.particles();
  const Frame f = frame_with_walls(system);
  const auto found = dem::interactions(system);
  const std::vector<bool> carrying = dem::force_carrying_spheres(system);
  render_png(png, {1000, 1000}, set_colours, [&] {
    draw_axes(f, title);
    for (std::size_t i = 0; i < p.size(); ++i) {
      plcol0(carrying[i] ? black : unloaded);
      const double r = micrometre * p.radius[i];
      plarc(micrometre * p.position[i].x(), micrometre * p.position[i].y(), r, r, 0.0, 360.0, 0.0, carrying[i]);
    }
    draw_walls(system.walls(), f);
    draw_interactions(found, dem::InteractionKind::long_range, loaded_long_range, 5); // cross
    draw_key("black: force-carrying rods   light: the others   x: loaded electro-chemical interactions");
  });
}

} // namespace benderlab::cli
