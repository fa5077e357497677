// pbx_compare_patch_files A.h5 B.h5 [max_relative_difference]
// Compares every dataset under /fields of two pbxshock patch files (dumps or checkpoints) and
// prints the largest absolute and relative differences. Exit 0 when every value agrees within
// the tolerance (default 0: bit for bit), 1 when not, 2 on a usage or file error.
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

bool read_all(hid_t file, const std::string& name, std::vector<double>& v) {
  hid_t d = H5Dopen2(file, ("/fields/" + name).c_str(), H5P_DEFAULT);
  if (d < 0) return false;
  hid_t s = H5Dget_space(d);
  v.resize(size_t(H5Sget_simple_extent_npoints(s)));
  const bool ok = H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0;
  H5Sclose(s);
  H5Dclose(d);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s A.h5 B.h5 [max_relative_difference]\n", argv[0]);
    return 2;
  }
  const double tol = argc > 3 ? std::atof(argv[3]) : 0.0;
  hid_t a = H5Fopen(argv[1], H5F_ACC_RDONLY, H5P_DEFAULT), b = H5Fopen(argv[2], H5F_ACC_RDONLY, H5P_DEFAULT);
  if (a < 0 || b < 0) {
    std::fprintf(stderr, "cannot open %s or %s\n", argv[1], argv[2]);
    return 2;
  }
  std::vector<std::string> names;
  hid_t g = H5Gopen2(a, "fields", H5P_DEFAULT);
  H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names);
  H5Gclose(g);
  bool pass = !names.empty();
  for (const auto& n : names) {
    std::vector<double> va, vb;
    if (!read_all(a, n, va) || !read_all(b, n, vb) || va.size() != vb.size()) {
      std::printf("%-28s missing or of different size in %s\n", n.c_str(), argv[2]);
      pass = false;
      continue;
    }
    double max_abs = 0, max_rel = 0;
    long differ = 0;
    for (size_t k = 0; k < va.size(); ++k) {
      const double d = std::fabs(va[k] - vb[k]), scale = std::fmax(std::fabs(va[k]), std::fabs(vb[k]));
      differ += va[k] != vb[k];
      max_abs = std::fmax(max_abs, d);
      if (scale > 0) max_rel = std::fmax(max_rel, d / scale);
      if (std::isnan(va[k]) != std::isnan(vb[k])) max_rel = INFINITY;
    }
    std::printf("%-28s %8zu values, %6ld differ, max |diff| %.3e, max rel %.3e\n", n.c_str(), va.size(), differ, max_abs, max_rel);
    if (max_rel > tol) pass = false;
  }
  H5Fclose(a);
  H5Fclose(b);
  std::printf("%s (tolerance %.1e)\n", pass ? "MATCH" : "DIFFER", tol);
  return pass ? 0 : 1;
}
