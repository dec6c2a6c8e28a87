#pragma once
// Least-squares fits of the water retention functions on measured water volumes, the way the
// thesis derives Table 2.3 (§2.3.1): first the main drying curve (eq. 2.3: alpha_d, n_d and,
// optionally, theta_R) on the drying path, each model volume being eq. 2.3 integrated over the
// specimen height under hydrostatic suction; then the main wetting curve (eq. 2.4: alpha_w, n_w,
// s*) on the wetting path, the specimen split into slices each on its scanning curve (eq. 2.5,
// 2.6). theta_0 is given, not fitted (the thesis measures it at full saturation).
//
// Solver: GSL gsl_multifit_nlinear trust region (Levenberg-Marquardt), central-difference
// Jacobian, on unbounded coordinates that keep every trial inside the bounds of eq. 2.3-2.6:
// log(alpha), log(n - 1), logit(theta_R / theta_0) and log(s_low - s*), where s_low is the lowest
// suction anywhere in the specimen on the wetting path, or 0 if that is positive. The start is the
// best point of a coarse grid (alpha 1e-5..1e-2 1/Pa, n 1.2..8, theta_R/theta_0 0.05..0.5,
// s_low - s* 0.3..30 kPa). Standard errors: sqrt(diag((J^T J)^-1) x residual variance), residual
// variance = sum of squares / (points - parameters), mapped through the coordinates (delta
// method); NaN when points == parameters. Errors: std::invalid_argument for bad input or fewer
// points than parameters, std::runtime_error when the solver fails to converge.
#include "benderlab/models/retention_data.hpp"
#include "benderlab/models/specimen_water.hpp"
#include "benderlab/models/water_retention.hpp"

#include <cstddef>
#include <optional>
#include <span>

namespace benderlab::models {

struct Estimate {
  double value = 0.0;
  double standard_error = 0.0;
};

struct FitQuality {
  std::size_t points = 0;
  std::size_t parameters = 0;
  double residual_rms_m3 = 0.0; // sqrt(sum of squared volume residuals / points)
  std::size_t iterations = 0;
};

struct DryingFitOptions {
  std::optional<double> fixed_theta_residual; // hold theta_R at this value instead of fitting it
};

struct DryingFit {
  Estimate alpha_per_pa;
  Estimate n;
  Estimate theta_residual; // standard error 0 when held fixed
  double theta_saturated = 0.0;
  FitQuality quality;
};

struct WettingFit {
  Estimate alpha_per_pa;
  Estimate n;
  Estimate wetting_shift_pa; // s*
  FitQuality quality;
};

DryingFit fit_main_drying(const Specimen& specimen, double theta_saturated,
                          std::span<const WaterVolumeMeasurement> drying,
                          const DryingFitOptions& options = {});

// `drying` is held (alpha_d, n_d, theta_R, theta_0); its standard errors are not propagated.
WettingFit fit_main_wetting(const Specimen& specimen, const DryingFit& drying,
                            const WettingStart& start,
                            std::span<const WaterVolumeMeasurement> wetting);

// The fitted curves as one model (eq. 2.3-2.6).
RetentionModel retention_model(const DryingFit& drying, const WettingFit& wetting);

} // namespace benderlab::models
