#include "benderlab/dem/measurements.hpp"

#include "disc_union_area.hpp"
#include "number_text.hpp"

#include <cmath>
#include <stdexcept>

namespace benderlab::dem {

template <int D>
double wall_normal_stress(const System<D>& system, std::size_t wall, double length_m, double thickness_m) {
  if (!(length_m > 0.0) || !(thickness_m > 0.0)) {
    throw std::invalid_argument("wall stress: length and thickness must be positive");
  }
  const Wall<D>& w = system.walls().at(wall);
  // The spheres push the wall against its normal (which points towards them).
  return -w.force_n.dot(w.normal) / (length_m * thickness_m);
}

double solid_area_m2(const Particles<2>& particles) {
  return disc_union_area(particles.position, particles.radius);
}

double void_ratio(const Particles<2>& particles, double region_area_m2) {
  const double solid = solid_area_m2(particles);
  if (!(region_area_m2 > solid) || !std::isfinite(region_area_m2)) {
    throw std::invalid_argument("void ratio: region area " + number_text(region_area_m2) +
                                " m^2 must be finite and larger than the solid area " + number_text(solid) +
                                " m^2");
  }
  return (region_area_m2 - solid) / solid;
}

LogFit fit_e_log_stress(const std::vector<double>& stress_pa, const std::vector<double>& void_ratio,
                        double low_pa, double high_pa) {
  if (stress_pa.size() != void_ratio.size()) {
    throw std::invalid_argument("e-log(sigma) fit: " + std::to_string(stress_pa.size()) + " stresses but " +
                                std::to_string(void_ratio.size()) + " void ratios");
  }
  if (!(low_pa > 0.0) || !(high_pa > low_pa) || !std::isfinite(high_pa)) {
    throw std::invalid_argument("e-log(sigma) fit: the range [" + number_text(low_pa) + ", " +
                                number_text(high_pa) + "] Pa must satisfy 0 < low < high");
  }
  // Sums about the first point in range, so that the normal equations do not cancel to rounding.
  LogFit fit;
  double x0 = 0.0;
  double y0 = 0.0;
  double sx = 0.0;
  double sy = 0.0;
  double sxx = 0.0;
  double sxy = 0.0;
  for (std::size_t k = 0; k < stress_pa.size(); ++k) {
    if (!(stress_pa[k] >= low_pa && stress_pa[k] <= high_pa)) continue;
    if (!std::isfinite(void_ratio[k])) {
      throw std::invalid_argument("e-log(sigma) fit: void ratio " + number_text(void_ratio[k]) + " at point " +
                                  std::to_string(k) + " is not finite");
    }
    const double x = std::log10(stress_pa[k]);
    if (fit.points == 0) {
      x0 = x;
      y0 = void_ratio[k];
    }
    const double dx = x - x0;
    const double dy = void_ratio[k] - y0;
    sx += dx;
    sy += dy;
    sxx += dx * dx;
    sxy += dx * dy;
    ++fit.points;
  }
  const auto count = static_cast<double>(fit.points);
  const double spread = fit.points < 2 ? 0.0 : sxx - sx * sx / count; // n var(log10 sigma)
  if (!(spread > 0.0)) {
    throw std::invalid_argument("e-log(sigma) fit: " + std::to_string(fit.points) + " of " +
                                std::to_string(stress_pa.size()) + " points lie in [" + number_text(low_pa) +
                                ", " + number_text(high_pa) + "] Pa; at least 2 distinct stresses are needed");
  }
  const double slope = (sxy - sx * sy / count) / spread;
  fit.index = -slope;
  fit.intercept = y0 + (sy - slope * sx) / count - slope * x0;
  return fit;
}

template double wall_normal_stress(const System<2>&, std::size_t, double, double);
template double wall_normal_stress(const System<3>&, std::size_t, double, double);

} // namespace benderlab::dem
