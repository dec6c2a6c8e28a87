#include "benderlab/models/retention_fit.hpp"

#include "invalid_input.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace benderlab::models {

namespace {

constexpr double per_kpa = 1e-3; // 1/kPa in 1/Pa
constexpr double kpa = 1e3;      // kPa in Pa

// The unbounded coordinate x the solver moves for a parameter that must stay inside bounds.
class Coordinate {
public:
  static Coordinate above(double lower) { return {Kind::above, lower, 0.0}; }
  static Coordinate below(double upper) { return {Kind::below, 0.0, upper}; }
  static Coordinate between(double lower, double upper) { return {Kind::between, lower, upper}; }

  double value(double x) const {
    switch (kind_) {
    case Kind::above: return lower_ + std::exp(x);
    case Kind::below: return upper_ - std::exp(x);
    case Kind::between: break;
    }
    return lower_ + (upper_ - lower_) / (1.0 + std::exp(-x));
  }
  double coordinate(double value) const {
    switch (kind_) {
    case Kind::above: return std::log(value - lower_);
    case Kind::below: return std::log(upper_ - value);
    case Kind::between: break;
    }
    return std::log((value - lower_) / (upper_ - value));
  }
  // |d value / d x|, which turns a standard error in x into one in the value (delta method).
  double slope(double x) const {
    if (kind_ != Kind::between) return std::exp(x);
    const double logistic = 1.0 / (1.0 + std::exp(-x));
    return (upper_ - lower_) * logistic * (1.0 - logistic);
  }

private:
  enum class Kind { above, below, between };
  Coordinate(Kind kind, double lower, double upper) : kind_(kind), lower_(lower), upper_(upper) {}
  Kind kind_;
  double lower_, upper_;
};

struct Parameter {
  const char* name;
  Coordinate coordinate;
  std::vector<double> start_grid; // values tried for the start
};

// Model water volume (m3) for the parameter values (in the order of the Parameters).
using VolumeModel =
    std::function<double(const std::vector<double>& values, const WaterVolumeMeasurement&)>;

struct Problem {
  std::vector<Parameter> parameters;
  std::span<const WaterVolumeMeasurement> measurements;
  VolumeModel volume;
  double volume_scale_m3; // residuals are divided by it so the solver sees O(1) numbers

  std::vector<double> values(const std::vector<double>& x) const {
    std::vector<double> v(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) v[i] = parameters[i].coordinate.value(x[i]);
    return v;
  }
  void residuals(const std::vector<double>& x, std::vector<double>& r) const {
    const std::vector<double> v = values(x);
    r.resize(measurements.size());
    for (std::size_t i = 0; i < measurements.size(); ++i)
      r[i] = (volume(v, measurements[i]) - measurements[i].water_volume_m3) / volume_scale_m3;
  }
  double sum_of_squares(const std::vector<double>& x) const {
    std::vector<double> r;
    residuals(x, r);
    double sum = 0.0;
    for (double ri : r) sum += ri * ri;
    return sum;
  }
};

struct FitResult {
  std::vector<Estimate> estimates;
  FitQuality quality;
};

void check_measurements(const Problem& problem, const char* what) {
  const std::size_t points = problem.measurements.size();
  const std::size_t parameters = problem.parameters.size();
  if (points < parameters) {
    std::string names;
    for (const Parameter& p : problem.parameters)
      names.append(names.empty() ? "" : ", ").append(p.name);
    throw_invalid_input(what, ": ", points, " measurements cannot determine ", parameters,
                        " parameters (", names, ")");
  }
  for (const WaterVolumeMeasurement& m : problem.measurements)
    if (!std::isfinite(m.reservoir_height_m) || !std::isfinite(m.water_volume_m3) ||
        m.water_volume_m3 < 0.0)
      throw_invalid_input(what, ": measurement at reservoir height ", m.reservoir_height_m,
                          " m with water volume ", m.water_volume_m3,
                          " m3: both must be finite and the volume >= 0");
}

// The best point of the Cartesian product of the parameters' start grids.
std::vector<double> grid_start(const Problem& problem) {
  const std::size_t p = problem.parameters.size();
  std::vector<std::size_t> index(p, 0);
  std::vector<double> x(p), best;
  double best_sum = std::numeric_limits<double>::infinity();
  while (true) {
    for (std::size_t i = 0; i < p; ++i)
      x[i] =
          problem.parameters[i].coordinate.coordinate(problem.parameters[i].start_grid[index[i]]);
    const double sum = problem.sum_of_squares(x);
    if (sum < best_sum) {
      best_sum = sum;
      best = x;
    }
    std::size_t i = 0; // odometer step
    while (i < p && ++index[i] == problem.parameters[i].start_grid.size()) index[i++] = 0;
    if (i == p) break;
  }
  if (best.empty())
    throw std::runtime_error("retention fit: no finite sum of squares on the start grid");
  return best;
}

// GSL calls back through C: exceptions must not cross it, so they are kept and rethrown.
struct Callback {
  const Problem* problem;
  std::exception_ptr error;
};

int gsl_residuals(const gsl_vector* x, void* data, gsl_vector* f) {
  auto& callback = *static_cast<Callback*>(data);
  try {
    std::vector<double> xv(x->size), r;
    for (std::size_t i = 0; i < x->size; ++i) xv[i] = gsl_vector_get(x, i);
    callback.problem->residuals(xv, r);
    for (std::size_t i = 0; i < r.size(); ++i) gsl_vector_set(f, i, r[i]);
  } catch (...) {
    callback.error = std::current_exception();
    return GSL_EDOM;
  }
  return GSL_SUCCESS;
}

FitResult solve(const Problem& problem, const char* what) {
  check_measurements(problem, what);
  const std::size_t n = problem.measurements.size();
  const std::size_t p = problem.parameters.size();
  std::vector<double> start = grid_start(problem);

  gsl_multifit_nlinear_parameters settings = gsl_multifit_nlinear_default_parameters();
  settings.fdtype = GSL_MULTIFIT_NLINEAR_CTRDIFF; // accurate J for the standard errors
  settings.h_df = std::cbrt(GSL_DBL_EPSILON);     // the optimal central-difference step
  const std::unique_ptr<gsl_multifit_nlinear_workspace, decltype(&gsl_multifit_nlinear_free)>
      workspace(gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &settings, n, p),
                &gsl_multifit_nlinear_free);
  if (!workspace) throw std::bad_alloc();
  Callback callback{&problem, nullptr};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = &gsl_residuals;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &callback;
  gsl_vector_view x0 = gsl_vector_view_array(start.data(), p);

  const auto fail_if = [&](int status, const char* stage) {
    if (callback.error) std::rethrow_exception(callback.error);
    if (status != GSL_SUCCESS)
      throw std::runtime_error(std::string(what) + ": " + stage + ": " + gsl_strerror(status));
  };
  fail_if(gsl_multifit_nlinear_init(&x0.vector, &fdf, workspace.get()), "start");

  // Tight tolerances: the model is smooth (fixed quadrature), so the solver can reach the
  // minimum to rounding; 15 rejected trust-region steps in a row (GSL_ENOPROG) mean it has.
  constexpr std::size_t max_iterations = 500;
  constexpr double xtol = 1e-13, gtol = 1e-15, ftol = 0.0;
  std::size_t iterations = 0;
  for (bool converged = false; !converged; ++iterations) {
    if (iterations == max_iterations)
      throw std::runtime_error(std::string(what) + ": no convergence in " +
                               std::to_string(max_iterations) + " iterations");
    const int status = gsl_multifit_nlinear_iterate(workspace.get());
    if (status == GSL_ENOPROG) {
      converged = true;
    } else {
      fail_if(status, "iteration");
      int info = 0;
      converged =
          gsl_multifit_nlinear_test(xtol, gtol, ftol, &info, workspace.get()) == GSL_SUCCESS;
    }
  }

  const gsl_vector* x = gsl_multifit_nlinear_position(workspace.get());
  const gsl_vector* f = gsl_multifit_nlinear_residual(workspace.get());
  double sum_of_squares = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum_of_squares += gsl_vector_get(f, i) * gsl_vector_get(f, i);
  const std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)> covariance(gsl_matrix_alloc(p, p),
                                                                           &gsl_matrix_free);
  if (!covariance) throw std::bad_alloc();
  fail_if(
      gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(workspace.get()), 0.0, covariance.get()),
      "covariance");
  const double residual_variance = n > p ? sum_of_squares / static_cast<double>(n - p)
                                         : std::numeric_limits<double>::quiet_NaN();

  FitResult result;
  for (std::size_t i = 0; i < p; ++i) {
    const Coordinate& c = problem.parameters[i].coordinate;
    const double xi = gsl_vector_get(x, i);
    const double se_x = std::sqrt(gsl_matrix_get(covariance.get(), i, i) * residual_variance);
    result.estimates.push_back({c.value(xi), c.slope(xi) * se_x});
  }
  result.quality = {n, p,
                    problem.volume_scale_m3 * std::sqrt(sum_of_squares / static_cast<double>(n)),
                    iterations};
  return result;
}

const std::vector<double> alpha_grid_per_pa{0.01 * per_kpa, 0.03 * per_kpa, 0.1 * per_kpa,
                                            0.3 * per_kpa,  1.0 * per_kpa,  3.0 * per_kpa,
                                            10.0 * per_kpa};
const std::vector<double> n_grid{1.2, 1.5, 2.0, 3.0, 5.0, 8.0};

Parameter alpha_parameter(const char* name) {
  return {name, Coordinate::above(0.0), alpha_grid_per_pa};
}
Parameter n_parameter(const char* name) { return {name, Coordinate::above(1.0), n_grid}; }

} // namespace

DryingFit fit_main_drying(const Specimen& specimen, double theta_saturated,
                          std::span<const WaterVolumeMeasurement> drying,
                          const DryingFitOptions& options) {
  constexpr const char* what = "main drying fit (eq. 2.3)";
  if (!(theta_saturated > 0.0 && theta_saturated <= specimen.porosity))
    throw_invalid_input(what, ": theta_0 = ", theta_saturated,
                        " must be in (0, porosity = ", specimen.porosity, "]");
  Problem problem{
      {alpha_parameter("alpha_d"), n_parameter("n_d")}, drying, {}, pore_volume_m3(specimen)};
  if (!options.fixed_theta_residual) {
    const std::vector<double> fractions{0.05, 0.2, 0.5};
    std::vector<double> grid;
    for (double fraction : fractions) grid.push_back(fraction * theta_saturated);
    problem.parameters.push_back({"theta_R", Coordinate::between(0.0, theta_saturated), grid});
  }
  problem.volume = [&](const std::vector<double>& v, const WaterVolumeMeasurement& m) {
    RetentionModel model;
    model.drying = {v[0], v[1]};
    model.theta_residual = options.fixed_theta_residual ? *options.fixed_theta_residual : v[2];
    model.theta_saturated = theta_saturated;
    return drying_water_volume_m3(specimen, model, m.reservoir_height_m);
  };
  const FitResult fit = solve(problem, what);
  const Estimate theta_residual = options.fixed_theta_residual
                                      ? Estimate{*options.fixed_theta_residual, 0.0}
                                      : fit.estimates[2];
  return {fit.estimates[0], fit.estimates[1], theta_residual, theta_saturated, fit.quality};
}

WettingFit fit_main_wetting(const Specimen& specimen, const DryingFit& drying,
                            const WettingStart& start,
                            std::span<const WaterVolumeMeasurement> wetting) {
  constexpr const char* what = "main wetting fit (eq. 2.4-2.6)";
  // s* must stay below every suction in the specimen along the path (eq. 2.4 is not defined
  // under s*); the lowest is at the base when the water level is highest.
  double lowest_suction = 0.0;
  for (const WaterVolumeMeasurement& m : wetting)
    lowest_suction =
        std::min(lowest_suction, suction_at_height_pa(specimen, m.reservoir_height_m, 0.0));
  const std::vector<double> shift_grid{lowest_suction - 0.3 * kpa, lowest_suction - 1.0 * kpa,
                                       lowest_suction - 3.0 * kpa, lowest_suction - 10.0 * kpa,
                                       lowest_suction - 30.0 * kpa};
  Problem problem{{alpha_parameter("alpha_w"),
                   n_parameter("n_w"),
                   {"s*", Coordinate::below(lowest_suction), shift_grid}},
                  wetting,
                  {},
                  pore_volume_m3(specimen)};
  const RetentionModel held = retention_model(drying, WettingFit{});
  problem.volume = [&](const std::vector<double>& v, const WaterVolumeMeasurement& m) {
    RetentionModel model = held;
    model.wetting = {v[0], v[1]};
    model.wetting_shift_pa = v[2];
    return wetting_water_volume_m3(specimen, model, start, m.reservoir_height_m);
  };
  const FitResult fit = solve(problem, what);
  return {fit.estimates[0], fit.estimates[1], fit.estimates[2], fit.quality};
}

RetentionModel retention_model(const DryingFit& drying, const WettingFit& wetting) {
  RetentionModel model;
  model.drying = {drying.alpha_per_pa.value, drying.n.value};
  model.wetting = {wetting.alpha_per_pa.value, wetting.n.value};
  model.wetting_shift_pa = wetting.wetting_shift_pa.value;
  model.theta_residual = drying.theta_residual.value;
  model.theta_saturated = drying.theta_saturated;
  return model;
}

} // namespace benderlab::models
