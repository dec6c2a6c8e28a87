#include "benderlab/experiments/compression_run.hpp"

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/specimen.hpp"
#include "benderlab/dem/stages.hpp"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace benderlab::experiments {
namespace {

using dem::BoxWall;
using dem::index_of;
using dem::System;

std::string kpa_text(double stress_pa) {
  std::ostringstream s;
  s << stress_pa / 1e3 << "kPa";
  return s.str();
}

// As dem/stages.hpp: the slab is one diameter of the largest sphere thick.
double slab_thickness_m(const System<2>& system) {
  const auto& radius = system.particles().radius;
  return 2.0 * *std::max_element(radius.begin(), radius.end());
}

CompressionRecord measure(const System<2>& system, const std::string& stage) {
  const double thickness = slab_thickness_m(system);
  const double width = dem::box_width_m(system);
  const double height = dem::box_height_m(system);
  CompressionRecord r;
  r.stage = stage;
  r.step = system.step_count();
  r.time_s = system.time_s();
  r.void_ratio = dem::void_ratio(system.particles(), dem::box_area_m2(system));
  r.top_stress_pa = dem::wall_normal_stress(system, index_of(BoxWall::top), width, thickness);
  r.bottom_stress_pa = dem::wall_normal_stress(system, index_of(BoxWall::bottom), width, thickness);
  r.vertical_stress_pa = 0.5 * (r.top_stress_pa + r.bottom_stress_pa);
  r.horizontal_stress_pa = dem::wall_normal_stress(system, index_of(BoxWall::right), height, thickness);
  const auto average = dem::average_stress(system, dem::box_area_m2(system) * thickness).total();
  r.average_stress_xx_pa = average(0, 0);
  r.average_stress_zz_pa = average(1, 1);
  const dem::Coordination c = dem::coordination(system);
  r.mechanical_per_rod = c.mechanical_per_rod;
  r.long_range_per_rod = c.long_range_per_rod;
  r.edge_to_face_contacts = c.edge_to_face_contacts;
  const dem::Energies e = system.energies();
  r.kinetic_j = e.kinetic_j();
  r.elastic_j = e.elastic_j();
  return r;
}

// Takes a record every `every` steps when asked often enough, and one whenever told to.
class Recorder {
public:
  Recorder(std::uint64_t every, std::vector<CompressionRecord>& records) : every_(every), records_(records) {}
  void when_due(const System<2>& system, const std::string& stage) {
    if (system.step_count() >= next_) take(system, stage);
  }
  std::size_t take(const System<2>& system, const std::string& stage) {
    records_.push_back(measure(system, stage));
    next_ = system.step_count() - system.step_count() % every_ + every_;
    return records_.size() - 1;
  }

private:
  std::uint64_t every_;
  std::uint64_t next_ = 0;
  std::vector<CompressionRecord>& records_;
};

// The stress a 1-D stage compared with its target, for a record.
double controlled_stress_pa(const CompressionRecord& r, LegDirection direction) {
  return dem::controlled_stress_pa(r.top_stress_pa, r.bottom_stress_pa, direction == LegDirection::load);
}

// Records [first, last] of one leg, the first being where it started.
struct LegRecords {
  std::size_t first = 0;
  std::size_t last = 0;
};

LegFit fit_leg(const std::vector<CompressionRecord>& records, LegRecords leg, double preconsolidation_pa,
               std::string name, LegDirection direction) {
  LegFit fit;
  fit.leg = std::move(name);
  fit.direction = direction;
  std::vector<double> stress, e;
  for (std::size_t k = leg.first; k <= leg.last; ++k) {
    stress.push_back(records[k].vertical_stress_pa);
    e.push_back(records[k].void_ratio);
  }
  // Loading: the virgin part above the pre-consolidation stress; all of the leg when it never
  // gets there (a reload below an earlier peak).
  const auto range_above = [&](double floor) {
    double low = std::numeric_limits<double>::infinity(), high = 0.0;
    std::size_t n = 0;
    for (double s : stress) {
      if (!(s > floor)) continue;
      low = std::min(low, s), high = std::max(high, s), ++n;
    }
    return std::tuple{low, high, n};
  };
  auto [low, high, n] = range_above(direction == LegDirection::load ? preconsolidation_pa : 0.0);
  if (n < 2) std::tie(low, high, n) = range_above(0.0);
  fit.low_pa = n > 0 ? low : 0.0;
  fit.high_pa = high;
  try {
    const dem::LogFit f = dem::fit_e_log_stress(stress, e, fit.low_pa, fit.high_pa);
    fit.fitted = true;
    fit.index = f.index;
    fit.points = f.points;
  } catch (const std::invalid_argument& error) {
    fit.why_not = error.what();
  }
  return fit;
}

// Maps the progress of a stage that moves the controlled stress from `from` to `to` onto its leg,
// which goes from `leg_from` to `leg_to`.
double leg_fraction(double fraction, double from, double to, double leg_from, double leg_to) {
  const double f = (from + fraction * (to - from) - leg_from) / (leg_to - leg_from);
  return std::clamp(f, 0.0, 1.0);
}

} // namespace

std::string leg_name(const std::vector<OedometerLeg>& path, std::size_t index) {
  const OedometerLeg& leg = path.at(index);
  const auto same = std::count_if(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(index) + 1,
                                  [&](const OedometerLeg& l) { return l.direction == leg.direction; });
  return std::string(leg.direction == LegDirection::load ? "load_" : "unload_") + std::to_string(same) + "_" +
         kpa_text(leg.target_stress_pa);
}

CompressionResult run_compression(const CompressionScene& scene, const CompressionProgress& progress,
                                  const MilestoneCallback& on_milestone) {
  CompressionResult result;
  Recorder recorder(scene.record_every_steps, result.records);
  System<2> system(dem::generate_gas(scene.parameters, scene.specimen), scene.system);
  result.time_step_s = system.time_step_s();
  const auto milestone = [&](std::string name, MilestoneKind kind, std::size_t record) {
    result.milestones.push_back({std::move(name), kind, record});
    if (on_milestone) on_milestone(result.milestones.back(), system);
  };
  const auto report = [&](const std::string& stage, double fraction) {
    if (progress) progress(stage, fraction);
  };
  const auto stage_callback = [&](const std::string& stage) {
    return [&, stage](double fraction) {
      recorder.when_due(system, stage);
      report(stage, fraction);
    };
  };

  recorder.take(system, "gas");
  dem::compress_isotropically(system, scene.isotropic, stage_callback("isotropic_compression"));
  recorder.take(system, "isotropic_compression");
  dem::relax(system, scene.relaxation, stage_callback("relaxation"));
  const std::size_t prepared = recorder.take(system, "relaxation");
  result.initial_void_ratio = result.records[prepared].void_ratio;
  milestone("preparation", MilestoneKind::preparation, prepared);

  dem::OneDimensionalSettings stage = scene.oedometer;
  stage.progress_interval_steps = std::min(stage.progress_interval_steps, scene.record_every_steps);
  std::vector<LegRecords> legs;
  for (std::size_t k = 0; k < scene.path.size(); ++k) {
    const OedometerLeg& leg = scene.path[k];
    const std::string name = leg_name(scene.path, k);
    std::vector<double> holds; // below the target; one at the target is the leg's end
    for (double h : scene.hold_points_pa) {
      if (loading_leg_holding(scene.path, h) == k && h < leg.target_stress_pa) holds.push_back(h);
    }
    LegRecords records{result.records.size() - 1, 0};
    const double leg_from = controlled_stress_pa(result.records.back(), leg.direction);
    std::vector<double> stops = holds;
    stops.push_back(leg.target_stress_pa);
    for (std::size_t s = 0; s < stops.size(); ++s) {
      const double from = controlled_stress_pa(result.records.back(), leg.direction);
      const bool due = leg.direction == LegDirection::load ? from < stops[s] : from > stops[s];
      if (due) {
        stage.target_stress_pa = stops[s];
        const auto to_leg = [&, from, to = stops[s]](double fraction) {
          recorder.when_due(system, name);
          report(name, leg_fraction(fraction, from, to, leg_from, leg.target_stress_pa));
        };
        if (leg.direction == LegDirection::load) {
          dem::load_to_stress(system, stage, to_leg);
        } else {
          dem::unload_to_stress(system, stage, to_leg);
        }
      }
      const std::size_t at = recorder.take(system, name);
      if (s + 1 < stops.size()) milestone("hold_" + kpa_text(stops[s]), MilestoneKind::hold, at);
    }
    records.last = result.records.size() - 1;
    legs.push_back(records);
    milestone(name, leg.direction == LegDirection::load ? MilestoneKind::load_end : MilestoneKind::unload_end,
              records.last);
    for (double h : scene.hold_points_pa) {
      if (loading_leg_holding(scene.path, h) == k && h == leg.target_stress_pa) {
        milestone("hold_" + kpa_text(h), MilestoneKind::hold, records.last);
      }
    }
  }

  double preconsolidation_pa = 0.0;
  for (std::size_t k = 0; k < legs.size(); ++k) {
    result.fits.push_back(fit_leg(result.records, legs[k], preconsolidation_pa, leg_name(scene.path, k),
                                  scene.path[k].direction));
    preconsolidation_pa = std::max(preconsolidation_pa, result.records[legs[k].last].vertical_stress_pa);
  }
  return result;
}

} // namespace benderlab::experiments
