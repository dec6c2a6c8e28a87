#include "built_in_clay_scene.hpp"

namespace benderlab::cli {

// Thesis Table 3.1 material and Table 3.2 Simulation 3 fluid (water pH 4: kCoul 0.5 N/m, rod ends
// positive, faces negative), 20 rods of 19 spheres instead of 300, isotropic walls at 10 m/s (twice
// the default) and loaded to 20 kPa at twice the thesis' wall step.
std::string_view built_in_clay_scene_toml() {
  return R"(title = "built-in clay: 20 rods, water pH 4, 20 kPa"
bond_rest_overlap_m = 0.5e-6

[contact]
normal_stiffness_n_m = 1.0e3
normal_damping_kg_s = 5.7e-8
tangential_stiffness_n_m = 285.714285714286
tangential_damping_kg_s = 1.62857142857143e-8
friction_coefficient = 0.3
rolling_stiffness_n_m = 400.0
rolling_damping_kg_s = 2.28e-8
rolling_friction_coefficient = 0.3

[coulomb]
stiffness_n_m = 0.5
range_m = 0.5e-6

[specimen]
rods = 20
sphere_count = 19
radius_m = 0.5e-6
density_kg_m3 = 2605.0
charges = "ends_positive"
void_ratio = 20.0
seed = 3

[isotropic]
wall_speed_m_s = 10.0

[relaxation]

[oedometer]
wall_step_m = 3.2e-11
path = [{ load_to_pa = 20e3 }]

[run]
threads = 1
record_every_steps = 20000
)";
}

} // namespace benderlab::cli
