#pragma once
// Tables and values that every kind of DEM scene file reads the same way (docs/scene-format.md):
// the material ([contact], [wall_contact], [coulomb], bond_rest_overlap_m), rod charges and the
// engine settings of [run]. One reader each, so the formats cannot drift apart.
#include "strict_toml.hpp"

#include "benderlab/dem/interaction_parameters.hpp"
#include "benderlab/dem/rods.hpp"
#include "benderlab/dem/stages.hpp"
#include "benderlab/dem/system.hpp"

namespace benderlab::experiments {

// The root must declare "contact", "wall_contact", "coulomb" and "bond_rest_overlap_m". [contact]
// is required (its normal stiffness too), [wall_contact] starts from [contact], [coulomb] is
// optional with both keys required; the background damping is left at 0 for the caller.
dem::InteractionParameters read_material(StrictTable& root);

// The key "charges" of `t`: "none", "all_negative" or "ends_positive"; `fallback` when left out.
dem::RodCharges read_rod_charges(StrictTable& t, dem::RodCharges fallback);

// The keys time_step_s, time_step_fraction, threads and skin_m of `t` (declared by the caller)
// into `settings`, keeping its values for the keys left out.
void read_system_settings(StrictTable& t, dem::SystemSettings& settings);

// The [relaxation] table of the compression and cell scenes: background_damping_kg_s,
// kinetic_to_elastic, repulsive_packing and max_steps, the rest at dem::RelaxationSettings' defaults.
dem::RelaxationSettings read_relaxation(StrictTable& t);

} // namespace benderlab::experiments
