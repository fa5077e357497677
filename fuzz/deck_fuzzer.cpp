// libFuzzer harness of the deck reader and validator: bytes in, then either one clean
// pbxshock::InputError or a valid RunConfig out. Anything else is a bug and ends the run as a
// crash: another exception type, a sanitizer report, a RunConfig that breaks the invariants
// below, or a defaulted deck that does not read back to itself (docs/output.md promises that
// rerunning deck_defaulted.xml reproduces the run).
#include <Teuchos_XMLParameterListHelpers.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <typeinfo>

#include "core/error.hpp"
#include "input/deck_reader.hpp"
#include "run/run_config.hpp"

namespace {

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "deck_fuzzer: BUG: %s\n", what.c_str());
  std::abort();
}

// What the rest of the code relies on once a deck has been read (the Mesh and the solver
// assume these without checking again).
void check_invariants(const pbxshock::RunConfig& c) {
  const auto& m = c.mesh;
  if (m.dim < 1 || m.dim > 3) fail("mesh.dim = " + std::to_string(m.dim));
  for (int d = 0; d < m.dim; ++d) {
    if (m.cells[d] < 1 || m.patch_cells[d] < 3 || m.cells[d] % m.patch_cells[d] != 0)
      fail("mesh cells/patch_cells along axis " + std::to_string(d));
    if (!(m.hi[d] > m.lo[d])) fail("mesh bounds along axis " + std::to_string(d));
  }
  if (!(c.time.end_time > 0) || !(c.time.cfl > 0 && c.time.cfl <= 1)) fail("time control out of range");
}

// The defaulted deck, written as the run writes deck_defaulted.xml, must read back to an
// identical defaulted list.
void check_round_trip(const Teuchos::ParameterList& defaulted) {
  std::ostringstream xml;
  Teuchos::writeParameterListToXmlOStream(defaulted, xml);
  Teuchos::ParameterList again;
  try {
    pbxshock::read_run_config(pbxshock::read_deck_string(xml.str(), "deck_defaulted.xml"), &again);
  } catch (const pbxshock::InputError& e) {
    fail(std::string("the defaulted deck does not read back: ") + e.what() + "\n" + xml.str());
  }
  if (!Teuchos::haveSameValues(again, defaulted)) fail("the defaulted deck reads back different:\n" + xml.str());
}

}  // namespace

// read_run_config touches neither Kokkos nor MPI (the driver calls it before either is set
// up), so there is nothing to initialize. DECK_FUZZER_VERBOSE=1 prints each input's answer
// (for checking seeds and reproducers by hand).
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool verbose = std::getenv("DECK_FUZZER_VERBOSE") != nullptr;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    Teuchos::ParameterList defaulted;
    const pbxshock::RunConfig config = pbxshock::read_run_config(pbxshock::read_deck_string(text, "fuzz.xml"), &defaulted);
    check_invariants(config);
    check_round_trip(defaulted);
    if (verbose) std::fprintf(stderr, "deck_fuzzer: valid deck\n");
  } catch (const pbxshock::InputError& e) {
    // The expected answer to a bad deck.
    if (verbose) std::fprintf(stderr, "deck_fuzzer: InputError: %s\n", e.what());
  } catch (const std::exception& e) {
    fail(std::string("exception ") + typeid(e).name() + " escaped the reader: " + e.what());
  }
  return 0;
}
