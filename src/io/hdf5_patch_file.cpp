// HDF5 (C API, MPI-IO driver) reader and writer for patch files; used for field dumps and
// checkpoints alike, so a checkpoint can be opened in ParaView like any dump.
#include "io/hdf5_patch_file.hpp"

#include <hdf5.h>
#include <mpi.h>

#include "core/error.hpp"

namespace pbxshock {

namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw RunError("HDF5: " + what + " failed");
}

hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw RunError("HDF5: " + what + " failed");
  return id;
}

hid_t mpio_access() {
  hid_t fapl = checked(H5Pcreate(H5P_FILE_ACCESS), "property list");
  check(H5Pset_fapl_mpio(fapl, MPI_COMM_WORLD, MPI_INFO_NULL), "MPI-IO driver");
  return fapl;
}

// Writes rows [first, first + count) of a (total, cols...) dataset from `data`.
template <class T>
void write_rows(hid_t parent, const std::string& name, hid_t type, const std::vector<hsize_t>& dims, hsize_t first,
                hsize_t count, const T* data) {
  hid_t space = checked(H5Screate_simple(int(dims.size()), dims.data(), nullptr), "dataspace " + name);
  hid_t dset = checked(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create " + name);
  std::vector<hsize_t> start(dims.size(), 0), block = dims;
  start[0] = first;
  block[0] = count;
  check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, block.data(), nullptr), "select " + name);
  hid_t mem = checked(H5Screate_simple(int(block.size()), block.data(), nullptr), "memspace " + name);
  hid_t xfer = checked(H5Pcreate(H5P_DATASET_XFER), "transfer list");
  check(H5Pset_dxpl_mpio(xfer, H5FD_MPIO_COLLECTIVE), "collective transfer");
  check(H5Dwrite(dset, type, mem, space, xfer, data), "write " + name);
  H5Pclose(xfer);
  H5Sclose(mem);
  H5Dclose(dset);
  H5Sclose(space);
}

void read_rows(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims, hsize_t first, hsize_t count,
               double* data) {
  hid_t dset = H5Dopen2(parent, name.c_str(), H5P_DEFAULT);
  if (dset < 0) throw RunError("restart: dataset " + name + " is missing");
  hid_t space = checked(H5Dget_space(dset), "space " + name);
  std::vector<hsize_t> have(dims.size());
  if (H5Sget_simple_extent_ndims(space) != int(dims.size())) throw RunError("restart: " + name + " has the wrong rank");
  H5Sget_simple_extent_dims(space, have.data(), nullptr);
  if (have != dims) throw RunError("restart: " + name + " does not match this deck's mesh (patch count or size differs)");
  std::vector<hsize_t> start(dims.size(), 0), block = dims;
  start[0] = first;
  block[0] = count;
  check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, block.data(), nullptr), "select " + name);
  hid_t mem = checked(H5Screate_simple(int(block.size()), block.data(), nullptr), "memspace " + name);
  check(H5Dread(dset, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, data), "read " + name);
  H5Sclose(mem);
  H5Sclose(space);
  H5Dclose(dset);
}

void write_attribute(hid_t loc, const std::string& name, const double* v, hsize_t n) {
  hid_t space = checked(H5Screate_simple(1, &n, nullptr), "attribute space");
  hid_t a = checked(H5Acreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), "attribute " + name);
  check(H5Awrite(a, H5T_NATIVE_DOUBLE, v), "attribute " + name);
  H5Aclose(a);
  H5Sclose(space);
}

// H5Aiterate2 callback: keeps every scalar double attribute.
herr_t collect_scalar_attribute(hid_t loc, const char* name, const H5A_info_t*, void* out) {
  hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  hid_t space = H5Aget_space(a);
  if (H5Sget_simple_extent_npoints(space) == 1) {
    double v;
    if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) >= 0) (*static_cast<std::map<std::string, double>*>(out))[name] = v;
  }
  H5Sclose(space);
  H5Aclose(a);
  return 0;
}

struct Rows {
  hsize_t first, count, total;
};

Rows local_rows(const Mesh& mesh) {
  const auto& gids = mesh.local_gids();
  return Rows{hsize_t(gids.front()), hsize_t(gids.size()), hsize_t(mesh.tree().size())};
}

std::vector<hsize_t> field_dims(const Mesh& mesh, hsize_t rows) {
  const auto& s = mesh.shape();
  return {rows, hsize_t(s.n[2]), hsize_t(s.n[1]), hsize_t(s.n[0])};
}

}  // namespace

void write_patch_file(const std::string& path, const Mesh& mesh, const std::vector<PackField>& fields,
                      const std::map<std::string, double>& attributes) {
  const auto& s = mesh.shape();
  const Rows rows = local_rows(mesh);
  hid_t fapl = mpio_access();
  hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) throw RunError("cannot create " + path + " (is the output directory writable?)");

  for (const auto& [name, value] : attributes) write_attribute(file, name, &value, 1);
  const double shape_attr[3][3] = {{double(s.dim), 0, 0},
                                   {double(s.n[0]), double(s.n[1]), double(s.n[2])},
                                   {double(s.ng[0]), double(s.ng[1]), double(s.ng[2])}};
  write_attribute(file, "dimensions", shape_attr[0], 1);
  write_attribute(file, "patch_cells", shape_attr[1], 3);
  write_attribute(file, "ghosts", shape_attr[2], 3);

  // Patch metadata.
  hid_t patches = checked(H5Gcreate2(file, "patches", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group patches");
  std::vector<int> level;
  std::vector<long long> loc;
  std::vector<double> x0, dx;
  for (int lp = 0; lp < mesh.num_local(); ++lp) {
    const auto& node = mesh.tree().node(mesh.local_gids()[lp]);
    level.push_back(node.loc.level);
    for (int d = 0; d < 3; ++d) {
      loc.push_back(node.loc.lx[d]);
      x0.push_back(mesh.geometry(lp).x0[d]);
      dx.push_back(mesh.geometry(lp).dx[d]);
    }
  }
  write_rows(patches, "level", H5T_NATIVE_INT, {rows.total}, rows.first, rows.count, level.data());
  write_rows(patches, "logical_location", H5T_NATIVE_LLONG, {rows.total, 3}, rows.first, rows.count, loc.data());
  write_rows(patches, "x0", H5T_NATIVE_DOUBLE, {rows.total, 3}, rows.first, rows.count, x0.data());
  write_rows(patches, "dx", H5T_NATIVE_DOUBLE, {rows.total, 3}, rows.first, rows.count, dx.data());
  H5Gclose(patches);

  // Fields: copy each pack to the host once, then the interior of each variable.
  hid_t group = checked(H5Gcreate2(file, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group fields");
  std::map<const void*, Kokkos::View<Real*****, Layout, Kokkos::HostSpace>> host;
  std::vector<double> buffer(rows.count * s.interior_cells());
  for (const auto& f : fields) {
    auto it = host.find(f.pack.data());
    if (it == host.end()) it = host.emplace(f.pack.data(), Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.pack)).first;
    const auto& h = it->second;
    size_t n = 0;
    for (int p = 0; p < mesh.num_local(); ++p)
      for (int k = s.begin(2); k < s.end(2); ++k)
        for (int j = s.begin(1); j < s.end(1); ++j)
          for (int i = s.begin(0); i < s.end(0); ++i) buffer[n++] = h(p, f.var, k, j, i);
    write_rows(group, f.name, H5T_NATIVE_DOUBLE, field_dims(mesh, rows.total), rows.first, rows.count, buffer.data());
  }
  H5Gclose(group);
  check(H5Fclose(file), "close " + path);
}

std::map<std::string, double> read_patch_file(const std::string& path, const Mesh& mesh,
                                              const std::vector<PackField>& fields) {
  const auto& s = mesh.shape();
  const Rows rows = local_rows(mesh);
  hid_t fapl = mpio_access();
  H5E_auto2_t handler;
  void* data;
  H5Eget_auto2(H5E_DEFAULT, &handler, &data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our own message instead of HDF5's stack dump
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
  H5Eset_auto2(H5E_DEFAULT, handler, data);
  H5Pclose(fapl);
  if (file < 0) throw InputError("Output/restart_from: cannot open \"" + path + "\" as an HDF5 checkpoint");

  std::map<std::string, double> attributes;
  H5Aiterate2(file, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_scalar_attribute, &attributes);
  hid_t group = H5Gopen2(file, "fields", H5P_DEFAULT);
  if (group < 0) throw RunError("restart: " + path + " has no /fields group");
  std::vector<double> buffer(rows.count * s.interior_cells());
  std::map<const void*, Kokkos::View<Real*****, Layout, Kokkos::HostSpace>> host;
  for (const auto& f : fields) {
    read_rows(group, f.name, field_dims(mesh, rows.total), rows.first, rows.count, buffer.data());
    auto it = host.find(f.pack.data());
    if (it == host.end()) it = host.emplace(f.pack.data(), Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f.pack)).first;
    auto& h = it->second;
    size_t n = 0;
    for (int p = 0; p < mesh.num_local(); ++p)
      for (int k = s.begin(2); k < s.end(2); ++k)
        for (int j = s.begin(1); j < s.end(1); ++j)
          for (int i = s.begin(0); i < s.end(0); ++i) h(p, f.var, k, j, i) = buffer[n++];
  }
  for (const auto& f : fields) Kokkos::deep_copy(f.pack, host.at(f.pack.data()));
  H5Gclose(group);
  H5Fclose(file);
  return attributes;
}

}  // namespace pbxshock
