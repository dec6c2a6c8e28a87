#include "benderlab/waves/lattice_theory.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace benderlab::waves {

ShearWaveModel shear_wave_model(const LatticeSettings& s) {
  if (s.kind == LatticeKind::chain)
    throw std::invalid_argument("shear_wave_model: the chain is covered by chain_dispersion.hpp");
  const double kn = s.contact.normal_stiffness_n_m;
  const double kt = s.contact.tangential_stiffness_n_m;
  const double a = 2.0 * s.radius_m - s.overlap_m;
  const double prestress = kn * s.overlap_m / a; // f0 / a
  const double lever = 0.5 * a;
  const double mass = s.density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * std::pow(s.radius_m, 3);
  ShearWaveModel m;
  m.mass_kg = mass;
  m.rotational_mass_kg = 0.4 * mass * s.radius_m * s.radius_m / (lever * lever);
  if (s.kind == LatticeKind::square) {
    m.a_n_m = 4.0 * (kt - prestress);
    m.b_n_m = 2.0 * kt;
    m.c_n_m = 4.0 * kt;
    m.row_spacing_m = a;
  } else {
    m.a_n_m = 2.0 * kn + 6.0 * kt - 6.0 * prestress;
    m.b_n_m = 2.0 * std::sqrt(3.0) * kt;
    m.c_n_m = 8.0 * kt;
    m.row_spacing_m = a * std::sqrt(3.0) / 2.0;
  }
  m.e_n_m = 4.0 * kt;
  return m;
}

double acoustic_angular_frequency(const ShearWaveModel& m, double q) {
  const double s = std::sin(0.5 * q);
  const double c = std::cos(0.5 * q);
  // Symmetric form of the generalised problem: scale by M^(-1/2) on both sides.
  Eigen::Matrix2cd k;
  const std::complex<double> off(0.0, -m.b_n_m * std::sin(q) / std::sqrt(m.mass_kg * m.rotational_mass_kg));
  k << m.a_n_m * s * s / m.mass_kg, off, std::conj(off), (m.c_n_m * c * c + m.e_n_m) / m.rotational_mass_kg;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2cd> solver(k, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, solver.eigenvalues()(0)));
}

double long_wave_shear_speed(const ShearWaveModel& m) {
  const double per_q2 = m.a_n_m / 4.0 - m.b_n_m * m.b_n_m / (m.c_n_m + m.e_n_m);
  return m.row_spacing_m * std::sqrt(per_q2 / m.mass_kg);
}

double acoustic_cutoff_hz(const ShearWaveModel& m) {
  // The branch rises monotonically in the lattices here, but a scan costs nothing and does not
  // rely on it.
  double highest = 0.0;
  constexpr int samples = 2000;
  for (int k = 1; k <= samples; ++k)
    highest = std::max(highest, acoustic_angular_frequency(m, std::numbers::pi * k / samples));
  return highest / (2.0 * std::numbers::pi);
}

double long_wave_shear_modulus_n_m(const ShearWaveModel& m, const LatticeSettings& s) {
  const double a = 2.0 * s.radius_m - s.overlap_m;
  const double area_per_sphere = s.kind == LatticeKind::hexagonal ? a * m.row_spacing_m : a * a;
  const double c = long_wave_shear_speed(m);
  return c * c * m.mass_kg / area_per_sphere;
}

} // namespace benderlab::waves
