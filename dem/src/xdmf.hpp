#pragma once
// An XDMF file beside a snapshot, so ParaView (or VisIt) opens the spheres straight from the HDF5
// datasets: a point cloud (Polyvertex) with radius, rod, charge and velocity per sphere.
// Pseudo-2-D snapshots store (x, z); the viewer shows them in its x-y plane.
#include <cstddef>
#include <string>

namespace benderlab::dem {

std::string snapshot_xdmf(const std::string& hdf5_file_name, int dimension, std::size_t spheres, double time_s);

} // namespace benderlab::dem
