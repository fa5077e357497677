// Host vectors to device views through mirrors (on Serial and OpenMP they alias, but a GPU
// build needs the copies).
#include "geometry/device_shape.hpp"

namespace pbxshock {

namespace {
template <class T>
Kokkos::View<T*, Layout, MemSpace> upload(const std::string& label, const std::vector<T>& values) {
  Kokkos::View<T*, Layout, MemSpace> v(label, values.size());
  auto host = Kokkos::create_mirror_view(v);
  for (size_t n = 0; n < values.size(); ++n) host(n) = values[n];
  Kokkos::deep_copy(v, host);
  return v;
}
}  // namespace

DeviceShape to_device(const ShapeLevelset& s) {
  DeviceShape d;
  d.ops = upload("shape_ops", s.program.ops);
  d.vx = upload("shape_vertices_x", s.program.vx);
  d.vy = upload("shape_vertices_y", s.program.vy);
  d.pieces = upload("shape_boundary_pieces", s.pieces);
  return d;
}

}  // namespace pbxshock
