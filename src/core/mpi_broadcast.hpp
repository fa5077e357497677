// Broadcasting a string from one rank to all (a deck's text, an error message).
#pragma once
#include <mpi.h>

#include <string>

namespace pbxshock {

// On return every rank's `text` holds root's.
inline void broadcast_string(std::string& text, int root) {
  long n = long(text.size());
  MPI_Bcast(&n, 1, MPI_LONG, root, MPI_COMM_WORLD);
  text.resize(n);
  MPI_Bcast(text.data(), int(n), MPI_CHAR, root, MPI_COMM_WORLD);
}

// Collective: the text of the lowest rank whose `text` is non-empty, on every rank ("" when no
// rank has one); `root_out` (optional) gets that rank, or -1. One message for a problem that
// some ranks found, so that all ranks can stop together.
inline std::string first_rank_text(std::string text, int* root_out = nullptr) {
  int rank, nranks;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  int mine = text.empty() ? nranks : rank, root = nranks;
  MPI_Allreduce(&mine, &root, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (root_out) *root_out = root == nranks ? -1 : root;
  if (root == nranks) return "";
  broadcast_string(text, root);
  return text;
}

}  // namespace pbxshock
