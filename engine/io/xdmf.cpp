#include "io/xdmf.hpp"

#include <sstream>

namespace sphs::io {

std::string xdmf_text(const std::string& hdf5_file_name, double time,
                      const std::vector<XdmfGroup>& groups) {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf xmlns:xi=\"http://www.w3.org/2003/XInclude\" Version=\"3.0\">\n"
    << " <Domain>\n";
  for (const XdmfGroup& g : groups) {
    auto item = [&](const XdmfDataset& d, const char* indent) {
      x << indent << "<DataItem Dimensions=\"" << g.n;
      if (d.columns > 1) x << ' ' << d.columns;
      x << "\" NumberType=\"" << d.number_type << "\" Precision=\"" << d.precision
        << "\" Format=\"HDF\">" << hdf5_file_name << ":/" << g.name << "/" << d.name
        << "</DataItem>\n";
    };
    x << "  <Grid Name=\"" << g.name << "\" GridType=\"Uniform\">\n"
      << "   <Time Value=\"" << time << "\"/>\n"
      << "   <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << g.n << "\"/>\n";
    for (const XdmfDataset& d : g.datasets) {
      if (d.name != "Coordinates") continue;
      x << "   <Geometry GeometryType=\"XYZ\">\n";
      item(d, "    ");
      x << "   </Geometry>\n";
    }
    for (const XdmfDataset& d : g.datasets) {
      if (d.name == "Coordinates") continue;
      x << "   <Attribute Name=\"" << d.name << "\" AttributeType=\""
        << (d.columns == 3 ? "Vector" : "Scalar") << "\" Center=\"Node\">\n";
      item(d, "    ");
      x << "   </Attribute>\n";
    }
    x << "  </Grid>\n";
  }
  x << " </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace sphs::io
