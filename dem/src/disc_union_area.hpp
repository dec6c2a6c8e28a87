#pragma once
// Exact area of a union of discs in a plane.
#include "benderlab/dem/geometry.hpp"

#include <vector>

namespace benderlab::dem {

// Area (m^2) of the union of the discs (centre, radius); radii must be positive and finite.
// Each disc contributes the arcs of its circle that no other disc covers, integrated with Green's
// theorem (area = 1/2 closed integral of x dz - z dx along the union's boundary): exact up to
// rounding for any number of overlaps, holes included, in O(N k log k) for k neighbours per disc.
double disc_union_area(const std::vector<Vec<2>>& centres, const std::vector<double>& radii);

} // namespace benderlab::dem
