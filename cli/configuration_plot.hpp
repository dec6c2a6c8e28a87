#pragma once
// A picture of a pseudo-2-D packing in the thesis' style (Figures 3.8, 3.12, 3.17): sphere outlines
// coloured by charge (+ red, - blue, none grey), walls as lines, mechanical contacts as open
// circles and long-range electro-chemical interactions as crosses. Lengths in micrometres.
#include "benderlab/dem/system.hpp"

#include <filesystem>
#include <string>

namespace benderlab::cli {

// Written under a temporary name and renamed; throws std::runtime_error naming the file.
void write_configuration_plot(const dem::System<2>& system, const std::string& title,
                              const std::filesystem::path& png);

// The force chains in the style of the thesis' Figure 4.11e-f: spheres of the rods that carry
// mechanical force (dem::force_carrying_spheres) filled black, the others light, and the loaded
// electro-chemical interactions (pairs within the Coulombian range) as grey crosses.
void write_force_chain_plot(const dem::System<2>& system, const std::string& title, const std::filesystem::path& png);

} // namespace benderlab::cli
