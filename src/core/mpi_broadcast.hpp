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

}  // namespace pbxshock
