// HDF5 (C API, MPI-IO driver) reader and writer for patch files; used for field dumps and
// checkpoints alike, so a checkpoint can be opened in ParaView like any dump.
#include "io/hdf5_patch_file.hpp"

#include <hdf5.h>
#include <mpi.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "core/error.hpp"
#include "core/mpi_broadcast.hpp"
#include "io/io_failure.hpp"

namespace pbxshock {

namespace {

// Open MPI's default MPI-IO layer (OMPIO) opens every file with a POSIX semaphore named after
// the file's base name alone (/dev/shm/sem.OMPIO_checkpoint_000210.h5.partial): a run killed
// while it holds one leaves it locked, and the next run that opens a file of that name (its
// restart, writing the same checkpoint) waits forever; two runs writing same-named files at
// once share it. ROMIO, Open MPI's other layer, keeps no such state. The choice must be made
// before MPI_Init, hence a static initializer (this file is in every program that writes);
// a user's own OMPI_MCA_io is kept.
const bool romio_chosen = [] { return setenv("OMPI_MCA_io", "romio321", 0) == 0; }();

// HDF5 prints its whole error stack to stderr by default; we report one line of our own.
// The guard silences it for one file operation and restores the caller's handler after.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &handler_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, handler_, data_); }

 private:
  H5E_auto2_t handler_;
  void* data_;
};

herr_t deepest_description(unsigned, const H5E_error2_t* e, void* out) {
  if (e->desc && *e->desc) *static_cast<std::string*>(out) = e->desc;
  return 0;
}

int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// One file being written or read: every failed HDF5 call becomes one RunError naming the
// file, why and what failed ("cannot write out/fields_000003.h5: File too large (...), while
// writing density"). Why: for a write, a direct check of the usual causes (the MPI-IO driver
// drops errno: io_failure), else the system's error when the call set errno, else HDF5's
// innermost message.
class FileOp {
 public:
  FileOp(std::string path, const char* verb, double bytes = 0)
      : path_(std::move(path)), verb_(verb), bytes_(bytes) {}
  const std::string& path() const { return path_; }
  bool writing() const { return verb_ != "read"; }

  template <class F>
  auto run(const std::string& what, F&& call) {
    errno = 0;
    const auto r = call();
    if (r < 0) fail(what);
    return r;
  }
  [[noreturn]] void fail(const std::string& what) const { throw RunError(message(what)); }
  // The message for the call that just failed (read errno and HDF5's stack before any other call).
  std::string message(const std::string& what) const {
    const int err = errno;
    std::string hdf5;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, deepest_description, &hdf5);
    // The direct checks come first: errno may be left over from a call HDF5 made and recovered from.
    std::string why = writing() ? write_failure_reason(path_, bytes_) : "";
    if (why.empty() && err != 0) why = std::strerror(err);
    if (why.empty()) why = hdf5.empty() ? "HDF5 error" : hdf5;
    return "cannot " + verb_ + " " + path_ + ": " + why + ", while " + what;
  }

 private:
  std::string path_, verb_;
  double bytes_;
};

// An HDF5 identifier closed when it goes out of scope. close() is the checked way (closing a
// dataset or the file flushes it, so it can fail like a write); the destructor only cleans
// up after an error. Then it closes property lists and dataspaces (memory only), and objects
// of a file being read; it leaves the objects of a file being written open, since closing
// them writes again and, for the file, cannot succeed (io_failure.hpp says why and how the
// process then ends). On several ranks it closes nothing: closing is collective, the other
// ranks may be elsewhere, and the error ends the run with MPI_Abort anyway.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  enum Kind { memory, object, file };
  Handle(hid_t id, Closer closer, Kind kind, const FileOp& op) : id_(id), closer_(closer), kind_(kind), op_(&op) {}
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_), kind_(o.kind_), op_(o.op_) { o.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ < 0) return;
    if (std::uncaught_exceptions() == 0) { closer_(id_); return; }
    if (world_size() > 1) return;
    if (kind_ == memory || !op_->writing()) closer_(id_);
    else if (kind_ == file) end_process_before_hdf5_shutdown();
  }
  hid_t id() const { return id_; }
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }
  void close(FileOp& op, const std::string& what) {
    const hid_t id = release();
    op.run(what, [&] { return closer_(id); });
  }

 private:
  hid_t id_;
  Closer closer_;
  Kind kind_;
  const FileOp* op_;
};

Handle mpio_access(FileOp& op) {
  Handle fapl(op.run("setting up MPI-IO", [] { return H5Pcreate(H5P_FILE_ACCESS); }), H5Pclose, Handle::memory, op);
  op.run("setting up MPI-IO", [&] { return H5Pset_fapl_mpio(fapl.id(), MPI_COMM_WORLD, MPI_INFO_NULL); });
  return fapl;
}

// Writes rows [first, first + count) of a (total, cols...) dataset from `data`.
template <class T>
void write_rows(FileOp& op, hid_t parent, const std::string& name, hid_t type, const std::vector<hsize_t>& dims,
                hsize_t first, hsize_t count, const T* data) {
  Handle space(op.run("making the dataspace of " + name, [&] { return H5Screate_simple(int(dims.size()), dims.data(), nullptr); }),
               H5Sclose, Handle::memory, op);
  Handle dset(op.run("creating dataset " + name,
                     [&] { return H5Dcreate2(parent, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT); }),
              H5Dclose, Handle::object, op);
  std::vector<hsize_t> start(dims.size(), 0), block = dims;
  start[0] = first;
  block[0] = count;
  op.run("selecting the rows of " + name,
         [&] { return H5Sselect_hyperslab(space.id(), H5S_SELECT_SET, start.data(), nullptr, block.data(), nullptr); });
  Handle mem(op.run("making the memory space of " + name, [&] { return H5Screate_simple(int(block.size()), block.data(), nullptr); }),
             H5Sclose, Handle::memory, op);
  Handle xfer(op.run("setting up the transfer", [] { return H5Pcreate(H5P_DATASET_XFER); }), H5Pclose, Handle::memory, op);
  op.run("setting up the transfer", [&] { return H5Pset_dxpl_mpio(xfer.id(), H5FD_MPIO_COLLECTIVE); });
  op.run("writing " + name, [&] { return H5Dwrite(dset.id(), type, mem.id(), space.id(), xfer.id(), data); });
  xfer.close(op, "setting up the transfer");
  mem.close(op, "making the memory space of " + name);
  dset.close(op, "closing dataset " + name);
  space.close(op, "making the dataspace of " + name);
}

void read_rows(FileOp& op, hid_t parent, const std::string& name, const std::vector<hsize_t>& dims, hsize_t first,
               hsize_t count, double* data) {
  const hid_t id = H5Dopen2(parent, name.c_str(), H5P_DEFAULT);
  if (id < 0) throw RunError("restart: dataset " + name + " is missing in " + op.path());
  Handle dset(id, H5Dclose, Handle::object, op);
  Handle space(op.run("making the dataspace of " + name, [&] { return H5Dget_space(dset.id()); }), H5Sclose, Handle::memory, op);
  std::vector<hsize_t> have(dims.size());
  if (H5Sget_simple_extent_ndims(space.id()) != int(dims.size())) throw RunError("restart: " + name + " has the wrong rank");
  op.run("reading the dimensions of " + name, [&] { return H5Sget_simple_extent_dims(space.id(), have.data(), nullptr); });
  if (have != dims) throw RunError("restart: " + name + " does not match this deck's mesh (patch count or size differs)");
  std::vector<hsize_t> start(dims.size(), 0), block = dims;
  start[0] = first;
  block[0] = count;
  op.run("selecting the rows of " + name,
         [&] { return H5Sselect_hyperslab(space.id(), H5S_SELECT_SET, start.data(), nullptr, block.data(), nullptr); });
  Handle mem(op.run("making the memory space of " + name, [&] { return H5Screate_simple(int(block.size()), block.data(), nullptr); }),
             H5Sclose, Handle::memory, op);
  op.run("reading " + name, [&] { return H5Dread(dset.id(), H5T_NATIVE_DOUBLE, mem.id(), space.id(), H5P_DEFAULT, data); });
  mem.close(op, "making the memory space of " + name);
  space.close(op, "making the dataspace of " + name);
  dset.close(op, "closing dataset " + name);
}

void write_attribute(FileOp& op, hid_t loc, const std::string& name, const double* v, hsize_t n) {
  Handle space(op.run("making an attribute space", [&] { return H5Screate_simple(1, &n, nullptr); }), H5Sclose, Handle::memory, op);
  Handle a(op.run("creating attribute " + name,
                  [&] { return H5Acreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT); }),
           H5Aclose, Handle::object, op);
  op.run("writing attribute " + name, [&] { return H5Awrite(a.id(), H5T_NATIVE_DOUBLE, v); });
  a.close(op, "closing attribute " + name);
  space.close(op, "making an attribute space");
}

// H5Aiterate2 callback: keeps every scalar double attribute.
herr_t collect_scalar_attribute(hid_t loc, const char* name, const H5A_info_t*, void* out) {
  hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  if (a < 0) return -1;
  hid_t space = H5Aget_space(a);
  if (space >= 0 && H5Sget_simple_extent_npoints(space) == 1) {
    double v;
    if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) >= 0) (*static_cast<std::map<std::string, double>*>(out))[name] = v;
  }
  if (space >= 0) H5Sclose(space);
  H5Aclose(a);
  return 0;
}

struct Rows {
  hsize_t first, count, total;
};

Rows local_rows(const Mesh& mesh) {
  // A rank may own no patch (a weighted partition): its block is empty, where its range starts.
  return Rows{hsize_t(mesh.partition()[mesh.rank()]), hsize_t(mesh.num_local()), hsize_t(mesh.tree().size())};
}

std::vector<hsize_t> field_dims(const Mesh& mesh, hsize_t rows) {
  const auto& s = mesh.shape();
  return {rows, hsize_t(s.n[2]), hsize_t(s.n[1]), hsize_t(s.n[0])};
}

// Whether every rank got here with `ok` (call only where every rank arrives: right after a
// collective open or close, so that a failure there ends the run with one message).
bool all_ok(bool ok) {
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

// A failure that every rank saw at the same collective call: the lowest failing rank's text.
[[noreturn]] void collective_failure(const std::string& mine) {
  int rank, nranks;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  int me = mine.empty() ? nranks : rank, root = nranks;
  MPI_Allreduce(&me, &root, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  std::string text = mine;
  broadcast_string(text, root);
  throw CollectiveRunError(text);
}

// Opens a checkpoint for a restart (collective), or throws the deck error that names it.
Handle open_checkpoint(FileOp& op, const std::string& path) {
  Handle fapl = mpio_access(op);
  const hid_t file_id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.id());
  fapl.close(op, "setting up MPI-IO");
  if (file_id < 0) throw InputError("Output/restart_from: cannot open \"" + path + "\" as an HDF5 checkpoint");
  return Handle(file_id, H5Fclose, Handle::file, op);
}

Handle open_patches_group(FileOp& op, const Handle& file, const std::string& path) {
  const hid_t patches_id = H5Gopen2(file.id(), "patches", H5P_DEFAULT);
  if (patches_id < 0) throw RunError("restart: " + path + " has no /patches group");
  return Handle(patches_id, H5Gclose, Handle::object, op);
}

// The patch count of a file: the rows of /patches/level.
hsize_t patch_rows(FileOp& op, const Handle& patches, const std::string& path) {
  hsize_t total = 0;
  const hid_t id = H5Dopen2(patches.id(), "level", H5P_DEFAULT);
  if (id < 0) throw RunError("restart: dataset level is missing in " + path);
  Handle dset(id, H5Dclose, Handle::object, op);
  Handle space(op.run("making the dataspace of level", [&] { return H5Dget_space(dset.id()); }), H5Sclose, Handle::memory,
               op);
  if (H5Sget_simple_extent_ndims(space.id()) != 1) throw RunError("restart: level has the wrong rank in " + path);
  op.run("reading the dimensions of level", [&] { return H5Sget_simple_extent_dims(space.id(), &total, nullptr); });
  return total;
}

}  // namespace

void write_patch_file(const std::string& path, const Mesh& mesh, const std::vector<PackField>& fields,
                      const std::map<std::string, double>& attributes, const std::vector<double>& patch_costs) {
  QuietHdf5 quiet;
  const auto& s = mesh.shape();
  const Rows rows = local_rows(mesh);
  FileOp op(path, "write", double(rows.total) * s.interior_cells() * sizeof(double) * fields.size());
  Handle fapl = mpio_access(op);
  errno = 0;
  const hid_t file_id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id());
  // Creating the file is collective and fails on every rank alike (a vanished directory):
  // agree, so the run ends with one message.
  const std::string create_error = file_id < 0 ? FileOp(path, "create").message("creating the file") : "";
  if (!all_ok(file_id >= 0)) {
    // Where some ranks did create it, closing it would wait for the others, which cannot:
    // leave it open and end the processes before HDF5's shutdown would try.
    if (!all_ok(file_id < 0)) end_process_before_hdf5_shutdown();
    collective_failure(create_error);
  }
  Handle file(file_id, H5Fclose, Handle::file, op);
  fapl.close(op, "setting up MPI-IO");

  for (const auto& [name, value] : attributes) write_attribute(op, file.id(), name, &value, 1);
  const double shape_attr[3][3] = {{double(s.dim), 0, 0},
                                   {double(s.n[0]), double(s.n[1]), double(s.n[2])},
                                   {double(s.ng[0]), double(s.ng[1]), double(s.ng[2])}};
  write_attribute(op, file.id(), "dimensions", shape_attr[0], 1);
  write_attribute(op, file.id(), "patch_cells", shape_attr[1], 3);
  write_attribute(op, file.id(), "ghosts", shape_attr[2], 3);

  // Patch metadata.
  Handle patches(op.run("creating group patches",
                        [&] { return H5Gcreate2(file.id(), "patches", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT); }),
                 H5Gclose, Handle::object, op);
  std::vector<int> level;
  std::vector<long long> loc;
  std::vector<double> x0, dx;
  for (int lp = 0; lp < mesh.num_local(); ++lp) {
    const LogicalLocation& leaf = mesh.tree().leaf(mesh.local_gids()[lp]);
    level.push_back(leaf.level);
    for (int d = 0; d < 3; ++d) {
      loc.push_back(leaf.lx[d]);
      x0.push_back(mesh.geometry(lp).x0[d]);
      dx.push_back(mesh.geometry(lp).dx[d]);
    }
  }
  write_rows(op, patches.id(), "level", H5T_NATIVE_INT, {rows.total}, rows.first, rows.count, level.data());
  write_rows(op, patches.id(), "logical_location", H5T_NATIVE_LLONG, {rows.total, 3}, rows.first, rows.count, loc.data());
  write_rows(op, patches.id(), "x0", H5T_NATIVE_DOUBLE, {rows.total, 3}, rows.first, rows.count, x0.data());
  write_rows(op, patches.id(), "dx", H5T_NATIVE_DOUBLE, {rows.total, 3}, rows.first, rows.count, dx.data());
  if (!patch_costs.empty()) {
    if (patch_costs.size() != size_t(mesh.num_local()))
      throw std::invalid_argument("write_patch_file: one cost per local patch is needed");
    write_rows(op, patches.id(), "cost", H5T_NATIVE_DOUBLE, {rows.total}, rows.first, rows.count, patch_costs.data());
  }
  patches.close(op, "closing group patches");

  // Fields: copy each pack to the host once, then the interior of each variable.
  Handle group(op.run("creating group fields",
                      [&] { return H5Gcreate2(file.id(), "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT); }),
               H5Gclose, Handle::object, op);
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
    write_rows(op, group.id(), f.name, H5T_NATIVE_DOUBLE, field_dims(mesh, rows.total), rows.first, rows.count,
               buffer.data());
  }
  group.close(op, "closing group fields");
  // Closing flushes the metadata (a full disk may show up only here) and is collective:
  // every rank arrives, so a failure here ends the run with one message too.
  const hid_t id = file.release();
  errno = 0;
  const bool closed = H5Fclose(id) >= 0;
  const std::string close_error = closed ? "" : op.message("closing the file");
  if (!closed) end_process_before_hdf5_shutdown();
  if (!all_ok(closed)) collective_failure(close_error);
}

std::vector<LogicalLocation> read_patch_locations(const std::string& path) {
  QuietHdf5 quiet;
  FileOp op(path, "read");
  Handle file = open_checkpoint(op, path);
  Handle patches = open_patches_group(op, file, path);
  const hsize_t total = patch_rows(op, patches, path);
  std::vector<double> level(total), lx(3 * total);
  read_rows(op, patches.id(), "level", {total}, 0, total, level.data());
  read_rows(op, patches.id(), "logical_location", {total, 3}, 0, total, lx.data());
  std::vector<LogicalLocation> leaves(total);
  for (hsize_t p = 0; p < total; ++p) {
    leaves[p].level = int(level[p]);
    for (int d = 0; d < 3; ++d) leaves[p].lx[d] = long(lx[3 * p + d]);
  }
  return leaves;
}

std::vector<double> read_patch_costs(const std::string& path) {
  QuietHdf5 quiet;
  FileOp op(path, "read");
  Handle file = open_checkpoint(op, path);
  Handle patches = open_patches_group(op, file, path);
  if (H5Lexists(patches.id(), "cost", H5P_DEFAULT) <= 0) return {};
  const hsize_t total = patch_rows(op, patches, path);
  std::vector<double> costs(total);
  read_rows(op, patches.id(), "cost", {total}, 0, total, costs.data());
  return costs;
}

std::map<std::string, double> read_patch_file(const std::string& path, const Mesh& mesh,
                                              const std::vector<PackField>& fields) {
  QuietHdf5 quiet;
  FileOp op(path, "read");
  const auto& s = mesh.shape();
  const Rows rows = local_rows(mesh);
  Handle file = open_checkpoint(op, path);

  // The rows must hold the patches this mesh gives those gids: a checkpoint written before
  // gids followed Morton order (2026-12-21), or by another mesh of the same patch count, would
  // otherwise put every patch's data in the wrong place.
  {
    Handle patches = open_patches_group(op, file, path);
    std::vector<double> stored(rows.count * 3), level(rows.count);
    read_rows(op, patches.id(), "logical_location", {rows.total, 3}, rows.first, rows.count, stored.data());
    read_rows(op, patches.id(), "level", {rows.total}, rows.first, rows.count, level.data());
    bool same = true;
    for (int lp = 0; lp < mesh.num_local(); ++lp) {
      const LogicalLocation& leaf = mesh.tree().leaf(mesh.local_gids()[lp]);
      same = same && level[lp] == leaf.level;
      for (int d = 0; d < 3; ++d) same = same && stored[3 * lp + d] == double(leaf.lx[d]);
    }
    patches.close(op, "closing group patches");
    if (!all_ok(same))
      throw InputError("Output/restart_from: \"" + path + "\" holds its patches in another order than this mesh "
                       "(a checkpoint of a pbxshock older than 2026-12-21, whose patch ids ran x fastest, or of "
                       "another mesh); it cannot be restarted from");
  }

  std::map<std::string, double> attributes;
  H5Aiterate2(file.id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_scalar_attribute, &attributes);
  const hid_t group_id = H5Gopen2(file.id(), "fields", H5P_DEFAULT);
  if (group_id < 0) throw RunError("restart: " + path + " has no /fields group");
  Handle group(group_id, H5Gclose, Handle::object, op);
  std::vector<double> buffer(rows.count * s.interior_cells());
  std::map<const void*, Kokkos::View<Real*****, Layout, Kokkos::HostSpace>> host;
  for (const auto& f : fields) {
    read_rows(op, group.id(), f.name, field_dims(mesh, rows.total), rows.first, rows.count, buffer.data());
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
  group.close(op, "closing group fields");
  file.close(op, "closing the file");
  return attributes;
}

}  // namespace pbxshock
