// pbxshock: runs a deck. Rank 0 reads the file and broadcasts it; every rank validates the
// same text, so a bad deck gives one message and exit code 2 on all ranks, never a hang.
#include <mpi.h>

#include <Teuchos_XMLParameterListHelpers.hpp>

#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/mpi_broadcast.hpp"
#include "core/types.hpp"
#include "input/deck_overrides.hpp"
#include "input/deck_reader.hpp"
#include "input/describe.hpp"
#include "pbx_version.hpp"
#include "run/run_config.hpp"
#include "run/simulation.hpp"

namespace {

const char* usage =
    "usage: pbxshock DECK.xml [-s Path/name=value ...]   run a deck (Teuchos ParameterList XML), with\n"
    "                               parameters overridden from the command line (validated like the deck's)\n"
    "       pbxshock --check DECK.xml [-s ...]   validate the deck and print it with every default filled in\n"
    "       pbxshock --describe    list every deck parameter: default, unit, allowed values, meaning\n"
    "       pbxshock --describe --markdown   the same as Markdown (docs/decks.md)\n"
    "       pbxshock --version     version, git commit, execution space, Kokkos and MPI versions\n"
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

std::string version_text() {
  char mpi[MPI_MAX_LIBRARY_VERSION_STRING];
  int len = 0;
  MPI_Get_library_version(mpi, &len);
  std::string mpi_line(mpi, len);
  mpi_line = mpi_line.substr(0, mpi_line.find_first_of(",\n"));
  std::ostringstream o;
  o << "pbxshock " << PBX_VERSION << "\n"
    << "git commit " << PBX_GIT_HASH << "\n"
    << "execution space " << pbxshock::ExecSpace::name() << "\n"
    << "Kokkos " << KOKKOS_VERSION / 10000 << "." << KOKKOS_VERSION / 100 % 100 << "." << KOKKOS_VERSION % 100 << "\n"
    << "MPI " << mpi_line << "\n";
  return o.str();
}

int run(int argc, char** argv, int rank, int nranks) {
  using namespace pbxshock;
  std::string deck_path;
  std::vector<std::string> overrides;
  bool describe = false, markdown = false, check = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--help" || arg == "-h") {
      if (rank == 0) std::cout << usage;
      return 0;
    }
    if (arg == "--version") {
      if (rank == 0) std::cout << version_text();
      return 0;
    }
    if (arg == "--describe") describe = true;
    else if (arg == "--markdown") markdown = true;
    else if (arg == "--check") check = true;
    else if (arg == "-s" || arg == "--set") {
      if (a + 1 >= argc) throw InputError(arg + ": needs Path/name=value after it");
      overrides.push_back(argv[++a]);
    } else if (!arg.empty() && arg[0] == '-') throw InputError("unknown option " + arg + "\n" + usage);
    else if (deck_path.empty()) deck_path = arg;
    else throw InputError("more than one deck given (" + deck_path + ", " + arg + ")");
  }
  if (describe) {
    if (rank == 0) markdown ? describe_markdown(deck_schema(), std::cout) : describe_text(deck_schema(), std::cout);
    return 0;
  }
  if (deck_path.empty()) throw InputError(std::string("no deck given\n") + usage);
  auto user = read_deck_string(broadcast_file(deck_path, rank), deck_path);
  const ListSpec schema = deck_schema();
  for (const auto& o : overrides) apply_override(user, schema, o);
  Teuchos::ParameterList defaulted;
  const RunConfig config = read_run_config(user, &defaulted);
  if (check) {
    // Valid: the deck as the run would see it, every default filled in, ready to be run itself.
    if (rank == 0) Teuchos::writeParameterListToXmlOStream(defaulted, std::cout);
    return 0;
  }
  if (rank == 0 && !overrides.empty()) {
    std::cout << "pbxshock: command-line overrides:";
    for (const auto& o : overrides) std::cout << " " << o;
    std::cout << std::endl;
  }
  Kokkos::ScopeGuard kokkos(argc, argv);
  int code = 0;
  try {
    Simulation sim(config, defaulted, std::cout);
    sim.run();
  } catch (const InputError&) {
    throw;
  } catch (const CollectiveRunError& e) {
    // Every rank has the same message: print it once and finish MPI cleanly. The barrier holds
    // the other ranks until rank 0 has written it: mpirun aborts the job when the first rank
    // exits with a nonzero code, and a rank 0 killed before printing loses the message (a CI
    // run of mpi2.bad_state_exits_3 once came back without it; not reproduced since).
    if (rank == 0) std::cerr << "pbxshock: run failed: " << e.what() << std::endl;
    if (nranks > 1) MPI_Barrier(MPI_COMM_WORLD);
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
  std::signal(SIGXFSZ, SIG_IGN);  // past a file-size limit a write fails (EFBIG, reported) instead of killing the run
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
