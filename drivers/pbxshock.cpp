// pbxshock: runs a deck. Rank 0 reads the file and broadcasts it; every rank validates the
// same text, so a bad deck gives one message and exit code 2 on all ranks, never a hang.
#include <mpi.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "core/mpi_broadcast.hpp"
#include "input/deck_reader.hpp"
#include "input/describe.hpp"
#include "run/run_config.hpp"
#include "run/simulation.hpp"

namespace {

const char* usage =
    "usage: pbxshock DECK.xml      run a deck (Teuchos ParameterList XML)\n"
    "       pbxshock --describe    list every deck parameter: default, unit, allowed values, meaning\n"
    "       pbxshock --describe --markdown   the same as Markdown (docs/decks.md)\n"
    "       pbxshock --help        this text\n"
    "Outputs go to Output/directory (default ./output). Exit codes: 0 done, 2 bad input, 3 run failed.\n"
    "Set OMP_PROC_BIND=spread OMP_PLACES=threads for OpenMP runs; run in parallel with mpirun -np N.\n";

std::string broadcast_file(const std::string& path, int rank) {
  std::string text;
  int status = 0;
  if (rank == 0) {
    std::ifstream in(path);
    if (in) {
      std::ostringstream s;
      s << in.rdbuf();
      text = s.str();
    } else {
      status = 1;
    }
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (status) throw pbxshock::InputError(path + ": cannot open the deck file");
  pbxshock::broadcast_string(text, 0);
  return text;
}

int run(int argc, char** argv, int rank, int nranks) {
  using namespace pbxshock;
  std::string deck_path;
  bool describe = false, markdown = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--help" || arg == "-h") {
      if (rank == 0) std::cout << usage;
      return 0;
    }
    if (arg == "--describe") describe = true;
    else if (arg == "--markdown") markdown = true;
    else if (!arg.empty() && arg[0] == '-') throw InputError("unknown option " + arg + "\n" + usage);
    else if (deck_path.empty()) deck_path = arg;
    else throw InputError("more than one deck given (" + deck_path + ", " + arg + ")");
  }
  if (describe) {
    if (rank == 0) markdown ? describe_markdown(deck_schema(), std::cout) : describe_text(deck_schema(), std::cout);
    return 0;
  }
  if (deck_path.empty()) throw InputError(std::string("no deck given\n") + usage);
  const auto user = read_deck_string(broadcast_file(deck_path, rank), deck_path);
  Teuchos::ParameterList defaulted;
  const RunConfig config = read_run_config(user, &defaulted);
  Kokkos::ScopeGuard kokkos(argc, argv);
  int code = 0;
  try {
    Simulation sim(config, defaulted, std::cout);
    sim.run();
  } catch (const InputError&) {
    throw;
  } catch (const CollectiveRunError& e) {
    // Every rank has the same message: print it once and finish MPI cleanly.
    if (rank == 0) std::cerr << "pbxshock: run failed: " << e.what() << std::endl;
    code = exit_run_error;
  } catch (const std::exception& e) {
    // A run error may strike one rank only (a bad cell, a failed write): say it and stop all.
    std::cerr << "pbxshock: run failed" << (nranks > 1 ? " on rank " + std::to_string(rank) : std::string()) << ": "
              << e.what() << std::endl;
    if (nranks > 1) MPI_Abort(MPI_COMM_WORLD, exit_run_error);
    code = exit_run_error;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, nranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  int code = 0;
  try {
    code = run(argc, argv, rank, nranks);
  } catch (const pbxshock::InputError& e) {
    if (rank == 0) std::cerr << "pbxshock: input error: " << e.what() << std::endl;
    code = pbxshock::exit_input_error;
  }
  MPI_Finalize();
  return code;
}
