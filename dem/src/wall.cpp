#include "benderlab/dem/wall.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace benderlab::dem {
namespace {

// Segment of the motion table that holds time t: index k with times[k] <= t < times[k+1].
std::size_t segment_of(const std::vector<double>& times, double t) {
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  return static_cast<std::size_t>(std::max<std::ptrdiff_t>(after - times.begin() - 1, 0));
}

double table_offset(const WallMotion& m, double t) {
  if (t <= m.times_s.front()) return m.offsets_m.front();
  if (t >= m.times_s.back()) return m.offsets_m.back();
  const std::size_t k = segment_of(m.times_s, t);
  const double w = (t - m.times_s[k]) / (m.times_s[k + 1] - m.times_s[k]);
  return m.offsets_m[k] + w * (m.offsets_m[k + 1] - m.offsets_m[k]);
}

} // namespace

template <int D> double Wall<D>::velocity_at(double time_s) const {
  if (motion.times_s.empty()) return motion.velocity_m_s;
  if (time_s < motion.times_s.front() || time_s >= motion.times_s.back()) return 0.0;
  const std::size_t k = segment_of(motion.times_s, time_s);
  return (motion.offsets_m[k + 1] - motion.offsets_m[k]) / (motion.times_s[k + 1] - motion.times_s[k]);
}

template <int D> void Wall<D>::advance(double time_s, double dt_s) {
  if (motion.times_s.empty()) {
    offset_m += motion.velocity_m_s * dt_s;
  } else {
    offset_m = table_offset(motion, time_s + dt_s);
  }
}

template <int D> void validate(const Wall<D>& wall) {
  auto refuse = [&wall](const std::string& what) {
    throw std::invalid_argument("wall '" + wall.name + "': " + what);
  };
  if (!wall.normal.allFinite() || std::abs(wall.normal.norm() - 1.0) > 1e-12) {
    refuse("normal must be a unit vector");
  }
  if (!std::isfinite(wall.offset_m) || !std::isfinite(wall.motion.velocity_m_s)) {
    refuse("offset and velocity must be finite");
  }
  const auto& m = wall.motion;
  if (m.times_s.size() != m.offsets_m.size()) refuse("motion table: times and offsets differ in number");
  if (m.times_s.size() == 1) refuse("motion table needs at least two rows");
  for (std::size_t k = 0; k < m.times_s.size(); ++k) {
    if (!std::isfinite(m.times_s[k]) || !std::isfinite(m.offsets_m[k])) {
      refuse("motion table row " + std::to_string(k + 1) + " is not finite");
    }
    if (k > 0 && !(m.times_s[k] > m.times_s[k - 1])) {
      refuse("motion table times must increase (row " + std::to_string(k + 1) + ")");
    }
  }
}

template struct Wall<2>;
template struct Wall<3>;
template void validate(const Wall<2>&);
template void validate(const Wall<3>&);

} // namespace benderlab::dem
