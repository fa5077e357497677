// XDMF 2 writer for patch files.
#include "io/xdmf.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iomanip>

#include "core/error.hpp"

namespace pbxshock {

void write_xdmf(const std::string& xmf_path, const std::string& h5_name, const Mesh& mesh,
                const std::vector<std::string>& field_names, double time) {
  errno = 0;
  std::ofstream x(xmf_path);
  if (!x) throw RunError("cannot write " + xmf_path + ": " + (errno ? std::strerror(errno) : "open failed"));
  errno = 0;
  const auto& s = mesh.shape();
  const auto& spec = mesh.spec();
  const long np = mesh.tree().size();
  // XDMF orders dimensions slowest first (z y x). 1D runs are shown as a one-cell-high strip.
  const bool three_d = s.dim == 3;
  const int nk = s.n[2], nj = s.n[1], ni = s.n[0];
  x << std::setprecision(17);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n<Domain>\n"
    << "<Grid Name=\"patches\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
    << "<Time Value=\"" << time << "\"/>\n";
  for (long g = 0; g < np; ++g) {
    const auto& loc = mesh.tree().leaf(int(g));
    double dx[3], x0[3];
    for (int d = 0; d < 3; ++d) {
      const long level_cells = mesh.tree().patches_at_level(loc.level)[d] * s.n[d];
      dx[d] = (spec.hi[d] - spec.lo[d]) / double(level_cells);
      x0[d] = spec.lo[d] + loc.lx[d] * s.n[d] * dx[d];
    }
    if (s.dim == 1) { dx[1] = dx[0]; x0[1] = 0; }
    x << "<Grid Name=\"patch" << g << "\" GridType=\"Uniform\">\n";
    if (three_d) {
      x << "<Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << nk + 1 << " " << nj + 1 << " " << ni + 1 << "\"/>\n"
        << "<Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n<DataItem Dimensions=\"3\" Format=\"XML\">" << x0[2] << " " << x0[1]
        << " " << x0[0] << "</DataItem>\n<DataItem Dimensions=\"3\" Format=\"XML\">" << dx[2] << " " << dx[1] << " " << dx[0]
        << "</DataItem>\n</Geometry>\n";
    } else {
      x << "<Topology TopologyType=\"2DCoRectMesh\" Dimensions=\"" << nj + 1 << " " << ni + 1 << "\"/>\n"
        << "<Geometry GeometryType=\"ORIGIN_DXDY\">\n<DataItem Dimensions=\"2\" Format=\"XML\">" << x0[1] << " " << x0[0]
        << "</DataItem>\n<DataItem Dimensions=\"2\" Format=\"XML\">" << dx[1] << " " << dx[0] << "</DataItem>\n</Geometry>\n";
    }
    const std::string shape = three_d ? std::to_string(nk) + " " + std::to_string(nj) + " " + std::to_string(ni)
                                      : std::to_string(nj) + " " + std::to_string(ni);
    for (const auto& name : field_names) {
      x << "<Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
        << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << shape << "\" Type=\"HyperSlab\">\n"
        << "<DataItem Dimensions=\"3 4\" Format=\"XML\">" << g << " 0 0 0 1 1 1 1 1 " << nk << " " << nj << " " << ni
        << "</DataItem>\n"
        << "<DataItem Dimensions=\"" << np << " " << nk << " " << nj << " " << ni
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name << ":/fields/" << name << "</DataItem>\n"
        << "</DataItem>\n</Attribute>\n";
    }
    x << "</Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  x.close();  // the last buffer is written here, so this is where a full disk shows
  if (!x) throw RunError("cannot write " + xmf_path + ": " + (errno ? std::strerror(errno) : "write error"));
}

}  // namespace pbxshock
