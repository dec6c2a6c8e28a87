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
  CompressionRecord r;
  r.stage = stage;
  r.step = system.step_count();
  r.time_s = system.time_s();
  r.void_ratio = dem::specimen_void_ratio(system);
  r.top_stress_pa = dem::wall_normal_stress(system, index_of(BoxWall::top), width, thickness);
  r.bottom_stress_pa = dem::wall_normal_stress(system, index_of(BoxWall::bottom), width, thickness);
  r.vertical_stress_pa = 0.5 * (r.top_stress_pa + r.bottom_stress_pa);
  r.horizontal_stress_pa = dem::specimen_horizontal_stress_pa(system, thickness);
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

// Takes a record every `every` steps when asked often enough, and one whenever told to. The next
// record is due at the first multiple of `every` after the last one taken, so a resumed run records
// where the uninterrupted one did.
class Recorder {
public:
  Recorder(std::uint64_t every, std::vector<CompressionRecord>& records) : every_(every), records_(records) {
    if (!records_.empty()) next_ = after(records_.back().step);
  }
  void when_due(const System<2>& system, const std::string& stage) {
    if (system.step_count() >= next_) take(system, stage);
  }
  std::size_t take(const System<2>& system, const std::string& stage) {
    records_.push_back(measure(system, stage));
    next_ = after(system.step_count());
    return records_.size() - 1;
  }

private:
  std::uint64_t after(std::uint64_t step) const { return step - step % every_ + every_; }

  std::uint64_t every_;
  std::uint64_t next_ = 0;
  std::vector<CompressionRecord>& records_;
};

// The stress a 1-D stage compared with its target, for a record.
double controlled_stress_pa(const CompressionRecord& r, LegDirection direction) {
  return dem::controlled_stress_pa(r.top_stress_pa, r.bottom_stress_pa, direction == LegDirection::load);
}

// Records [first, last] of one leg, the first being where it started (the end of preparation or
// of the leg before).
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

namespace {

// One stage of a run, in order: isotropic compression, relaxation, then the stops of the path.
struct PlannedStage {
  enum class Kind { isotropic, relaxation, stop } kind = Kind::isotropic;
  std::size_t leg = 0;     // stops: the leg, its target or a hold point below it
  double target_pa = 0.0;
  bool ends_leg = false;
};

constexpr std::size_t first_path_stage = 2; // after the isotropic compression and the relaxation

std::vector<PlannedStage> plan_stages(const CompressionScene& scene) {
  std::vector<PlannedStage> plan{{PlannedStage::Kind::isotropic}, {PlannedStage::Kind::relaxation}};
  for (std::size_t k = 0; k < scene.path.size(); ++k) {
    for (double h : scene.hold_points_pa) { // below the target; one at the target is the leg's end
      if (loading_leg_holding(scene.path, h) == k && h < scene.path[k].target_stress_pa) {
        plan.push_back({PlannedStage::Kind::stop, k, h, false});
      }
    }
    plan.push_back({PlannedStage::Kind::stop, k, scene.path[k].target_stress_pa, true});
  }
  return plan;
}

// Thrown from a stage's progress callback when the control asks to stop.
struct StopRequested {};

class Runner {
public:
  Runner(const CompressionScene& scene, System<2>& system, CompressionResult& result,
         const CompressionProgress& progress, const MilestoneCallback& on_milestone, const CompressionControl& control)
      : scene_(scene), system_(system), result_(result), recorder_(scene.record_every_steps, result.records),
        progress_(progress), on_milestone_(on_milestone), control_(control), plan_(plan_stages(scene)) {
    // Before any stage runs: the limit depends on the specimen's masses and time step.
    try {
      system.check_far_coulomb_interval(scene.oedometer.far_coulomb_every_steps);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(scene.file.string() + ": [oedometer] far_coulomb_every_steps: " + e.what());
    }
  }

  std::size_t stages() const { return plan_.size(); }

  // The oedometer path of a system that is already prepared.
  void run_path_of_prepared() {
    end_preparation();
    run(first_path_stage, nullptr);
  }

  // Runs stages [first, end); `resumed_from_pa` is the start stress of `first` when it is resumed.
  void run(std::size_t first, const double* resumed_from_pa) {
    for (std::size_t p = first; p < plan_.size(); ++p) {
      const bool resumed = p == first && resumed_from_pa != nullptr;
      stage_from_pa_ = resumed ? *resumed_from_pa : 0.0;
      stage_ = p;
      try {
        run_stage(p, resumed);
      } catch (const StopRequested&) {
        const CompressionCheckpoint checkpoint{p, stage_from_pa_, result_};
        if (control_.on_interrupt) control_.on_interrupt(checkpoint, system_);
        result_.interrupted = true;
        return;
      }
    }
    fit_legs();
  }

private:
  void run_stage(std::size_t p, bool resumed) {
    const PlannedStage& planned = plan_[p];
    switch (planned.kind) {
    case PlannedStage::Kind::isotropic: {
      if (!resumed) recorder_.take(system_, "gas");
      dem::IsotropicCompressionSettings settings = scene_.isotropic;
      settings.affine_velocity_given = resumed;
      dem::compress_isotropically(system_, settings, stage_callback("isotropic_compression"));
      recorder_.take(system_, "isotropic_compression");
      return;
    }
    case PlannedStage::Kind::relaxation: {
      const dem::StageReport relaxed = dem::relax(system_, scene_.relaxation, stage_callback("relaxation"));
      if (relaxed.stop == dem::StageStop::unloaded) result_.notes.push_back("relaxation: " + relaxed.why);
      end_preparation();
      return;
    }
    case PlannedStage::Kind::stop:
      run_stop(planned, resumed);
      return;
    }
  }

  void run_stop(const PlannedStage& planned, bool resumed) {
    const OedometerLeg& leg = scene_.path[planned.leg];
    const std::string name = leg_name(scene_.path, planned.leg);
    const LegDirection direction = leg.direction;
    const double leg_from = controlled_stress_pa(result_.records[leg_start_record()], direction);
    if (!resumed) stage_from_pa_ = controlled_stress_pa(result_.records.back(), direction);
    const double from = stage_from_pa_;
    const bool due = direction == LegDirection::load ? from < planned.target_pa : from > planned.target_pa;
    if (resumed || due) {
      dem::OneDimensionalSettings stage = scene_.oedometer;
      stage.progress_interval_steps = std::min(stage.progress_interval_steps, scene_.record_every_steps);
      stage.target_stress_pa = planned.target_pa;
      const auto to_leg = [&](double fraction) {
        recorder_.when_due(system_, name);
        report(name, leg_fraction(fraction, from, planned.target_pa, leg_from, leg.target_stress_pa));
      };
      const dem::StageReport done = direction == LegDirection::load ? dem::load_to_stress(system_, stage, to_leg)
                                                                    : dem::unload_to_stress(system_, stage, to_leg);
      if (done.stop == dem::StageStop::top_wall_free) result_.notes.push_back(name + ": " + done.why);
    }
    const std::size_t at = recorder_.take(system_, name);
    if (!planned.ends_leg) {
      milestone("hold_" + kpa_text(planned.target_pa), MilestoneKind::hold, at);
      return;
    }
    milestone(name, direction == LegDirection::load ? MilestoneKind::load_end : MilestoneKind::unload_end, at);
    for (double h : scene_.hold_points_pa) {
      if (loading_leg_holding(scene_.path, h) == planned.leg && h == leg.target_stress_pa) {
        milestone("hold_" + kpa_text(h), MilestoneKind::hold, at);
      }
    }
  }

  // The record labelled as the relaxation's end, as the full run labels it.
  void end_preparation() {
    const std::size_t prepared = recorder_.take(system_, "relaxation");
    result_.initial_void_ratio = result_.records[prepared].void_ratio;
    milestone("preparation", MilestoneKind::preparation, prepared);
  }

  // The record where the running leg started: the last end of preparation or of a leg.
  std::size_t leg_start_record() const {
    for (auto m = result_.milestones.rbegin(); m != result_.milestones.rend(); ++m) {
      if (m->kind != MilestoneKind::hold) return m->record;
    }
    throw std::logic_error("compression run: a leg before the end of preparation");
  }

  std::function<void(double)> stage_callback(const std::string& stage) {
    return [this, stage](double fraction) {
      recorder_.when_due(system_, stage);
      report(stage, fraction);
    };
  }

  void report(const std::string& stage, double fraction) {
    if (progress_) progress_(stage, fraction);
    if (control_.stop_requested && control_.stop_requested(system_)) throw StopRequested{};
    if (control_.checkpoint_due && control_.on_checkpoint && control_.checkpoint_due(system_))
      control_.on_checkpoint(CompressionCheckpoint{stage_, stage_from_pa_, result_}, system_);
  }

  void milestone(std::string name, MilestoneKind kind, std::size_t record) {
    result_.milestones.push_back({std::move(name), kind, record});
    if (on_milestone_) on_milestone_(result_.milestones.back(), system_);
  }

  void fit_legs() {
    std::vector<LegRecords> legs;
    std::size_t first = 0;
    for (const Milestone& m : result_.milestones) {
      if (m.kind == MilestoneKind::preparation) first = m.record;
      if (m.kind != MilestoneKind::load_end && m.kind != MilestoneKind::unload_end) continue;
      legs.push_back({first, m.record});
      first = m.record;
    }
    double preconsolidation_pa = 0.0;
    for (std::size_t k = 0; k < legs.size(); ++k) {
      result_.fits.push_back(fit_leg(result_.records, legs[k], preconsolidation_pa, leg_name(scene_.path, k),
                                     scene_.path[k].direction));
      preconsolidation_pa = std::max(preconsolidation_pa, result_.records[legs[k].last].vertical_stress_pa);
    }
  }

  const CompressionScene& scene_;
  System<2>& system_;
  CompressionResult& result_;
  Recorder recorder_;
  const CompressionProgress& progress_;
  const MilestoneCallback& on_milestone_;
  const CompressionControl& control_;
  std::vector<PlannedStage> plan_;
  double stage_from_pa_ = 0.0;
  std::size_t stage_ = 0; // the stage running, for checkpoints
};

} // namespace

CompressionResult run_compression(const CompressionScene& scene, const CompressionProgress& progress,
                                  const MilestoneCallback& on_milestone, const CompressionControl& control) {
  CompressionResult result;
  System<2> system(dem::generate_gas(scene.parameters, scene.specimen), scene.system);
  result.time_step_s = system.time_step_s();
  Runner(scene, system, result, progress, on_milestone, control).run(0, nullptr);
  return result;
}

CompressionResult resume_compression(const CompressionScene& scene, const CompressionCheckpoint& checkpoint,
                                     const dem::Snapshot<2>& snapshot, const CompressionProgress& progress,
                                     const MilestoneCallback& on_milestone, const CompressionControl& control) {
  CompressionResult result = checkpoint.so_far;
  result.interrupted = false;
  result.fits.clear();
  System<2> system(snapshot.state, snapshot.settings);
  Runner runner(scene, system, result, progress, on_milestone, control);
  const bool preparing = checkpoint.stage < first_path_stage;
  if (checkpoint.stage >= runner.stages() || result.records.empty() ||
      (!preparing && (result.milestones.empty() || result.milestones.front().kind != MilestoneKind::preparation))) {
    throw std::invalid_argument("resume compression: the checkpoint (stage " + std::to_string(checkpoint.stage) +
                                ", " + std::to_string(result.records.size()) + " records, " +
                                std::to_string(result.milestones.size()) + " milestones) does not fit scene " +
                                scene.file.string() + " (" + std::to_string(runner.stages()) + " stages)");
  }
  runner.run(checkpoint.stage, &checkpoint.stage_from_pa);
  return result;
}

CompressionResult compress_prepared(const CompressionScene& scene, const dem::Snapshot<2>& prepared,
                                    const std::string& source, const CompressionProgress& progress,
                                    const MilestoneCallback& on_milestone, const CompressionControl& control) {
  check_prepared_specimen(scene, prepared, source);
  dem::SystemSettings settings = prepared.settings; // its realised time step
  settings.threads = scene.system.threads;
  CompressionResult result;
  System<2> system(prepared.state, settings);
  result.time_step_s = system.time_step_s();
  Runner(scene, system, result, progress, on_milestone, control).run_path_of_prepared();
  return result;
}

} // namespace benderlab::experiments
