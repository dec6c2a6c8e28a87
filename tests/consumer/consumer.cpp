// Uses one public function of every module and checks an answer, so a package that links but
// resolves the wrong code still fails.
#include <benderlab/dem/collision.hpp>
#include <benderlab/dem/system.hpp>
#include <benderlab/experiments/dem_scene.hpp>
#include <benderlab/models/regular_packing.hpp>
#include <benderlab/signal/trace.hpp>
#include <benderlab/version.hpp>
#include <benderlab/waves/chain_dispersion.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace benderlab;
  const signal::Trace trace(0.0, 1e-6, {{"input", "V", {0.0, 1.0, 0.0}}});
  const double kn0_ratio =
      models::calibrate_kn0(models::Packing::simple_cubic, 1e-4, 1e8, 1e4) /
      models::calibrate_kn0(models::Packing::body_centred_cubic, 1e-4, 1e8, 1e4);
  const double m = dem::sphere_mass(0.5e-6, 2605.0);
  const dem::Collision c = dem::linear_collision(1e3, 5.7e-8, dem::reduced_mass(m, m));
  const double c0 = waves::long_wave_speed({4.0, 1.0, 0.5});
  // A scene read from text and run for a few steps: links the loader, the engine and OpenMP.
  const experiments::DemScene scene = experiments::parse_dem_scene(R"(
[run]
dimension = 2
steps = 10
[contact]
normal_stiffness_n_m = 1e3
[[sphere]]
position_m = [0.0, 0.0]
velocity_m_s = [1.0, 0.0]
radius_m = 0.5e-6
density_kg_m3 = 2605.0
)", "consumer.toml");
  dem::System<2> system(std::get<dem::SceneState<2>>(scene.state), scene.run.system);
  system.run(scene.run.steps);
  const double moved_m = system.particles().position[0].x();
  const bool ok = trace.size() == 3 && std::abs(kn0_ratio - 99503.6 / 40084.5) < 1e-3 &&
                  std::abs(c.duration_s - 2.6e-9) < 0.05e-9 && std::abs(c0 - 1.0) < 1e-12 &&
                  std::abs(moved_m - 10.0 * system.time_step_s()) < 1e-20;
  std::printf("benderlab %s consumer: %s\n", version, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
