#pragma once
// Planar walls: the plane n.x = offset, with unit normal n pointing towards the spheres. A wall
// moves along its normal only: at a constant velocity, or through a table of prescribed offsets
// (piecewise linear in time, held at the end values outside the table). Stress-controlled walls
// come with the compression stages.
#include "benderlab/dem/geometry.hpp"

#include <string>
#include <vector>

namespace benderlab::dem {

struct WallMotion {
  double velocity_m_s = 0.0;     // along the normal; used when the table is empty
  std::vector<double> times_s;   // strictly increasing
  std::vector<double> offsets_m; // offset at each time
};

template <int D> struct Wall {
  std::string name;
  Vec<D> normal = Vec<D>::Zero();
  double offset_m = 0.0;
  WallMotion motion;
  Vec<D> force_n = Vec<D>::Zero(); // force the spheres exerted on the wall in the last step

  // Velocity along the normal (m/s) and offset (m) at a time, from the motion.
  double velocity_at(double time_s) const;
  // Moves the wall from time_s to time_s + dt_s.
  void advance(double time_s, double dt_s);
};

// Throws std::invalid_argument naming the wall when the normal is not unit length or the motion
// table is not usable (sizes differ, times not increasing, non-finite values).
template <int D> void validate(const Wall<D>& wall);

} // namespace benderlab::dem
