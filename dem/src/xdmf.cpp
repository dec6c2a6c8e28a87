#include "xdmf.hpp"

#include <sstream>

namespace benderlab::dem {
namespace {

// One DataItem pointing at a dataset of the snapshot.
std::string data_item(const std::string& file, const std::string& dataset, const std::string& dimensions,
                      const char* number_type, int precision) {
  std::ostringstream x;
  x << "        <DataItem Dimensions=\"" << dimensions << "\" NumberType=\"" << number_type << "\" Precision=\""
    << precision << "\" Format=\"HDF\">" << file << ":" << dataset << "</DataItem>\n";
  return x.str();
}

} // namespace

std::string snapshot_xdmf(const std::string& file, int dimension, std::size_t spheres, double time_s) {
  const std::string n = std::to_string(spheres);
  const std::string vectors = n + " " + std::to_string(dimension);
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n    <Grid Name=\"spheres\" GridType=\"Uniform\">\n"
    << "      <Time Value=\"" << time_s << "\"/>\n"
    << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
    << "      <Geometry GeometryType=\"" << (dimension == 2 ? "XY" : "XYZ") << "\">\n"
    << data_item(file, "/particles/position", vectors, "Float", 8) << "      </Geometry>\n";
  const auto attribute = [&](const char* name, const char* type, const std::string& item) {
    x << "      <Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\"Node\">\n"
      << item << "      </Attribute>\n";
  };
  attribute("radius_m", "Scalar", data_item(file, "/particles/radius", n, "Float", 8));
  attribute("rod", "Scalar", data_item(file, "/particles/rod", n, "Int", 4));
  attribute("charge", "Scalar", data_item(file, "/particles/charge", n, "Char", 1));
  // XDMF vectors have three components; pseudo-2-D velocities have two, so they stay out.
  if (dimension == 3) attribute("velocity_m_s", "Vector", data_item(file, "/particles/velocity", vectors, "Float", 8));
  x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return x.str();
}

} // namespace benderlab::dem
