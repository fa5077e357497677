// The species fluxes are consistent with the mass flux (flux/species_flux.hpp): on the
// reacting HMX cross-check deck (quadrants that shock, shear and react, a piston, a wall; 40
// steps) the mass fractions of every cell still sum to 1 and none exceeds 1. With each rho Y_i
// reconstructed by ENO3 on its own the sums ended between 0.74 and 1.46.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "run_helpers.hpp"
#include "test_paths.hpp"

using testing_helpers::test_output_path;

TEST(SpeciesConsistency, MassFractionsOfAReactingShockedSolidSumToOne) {
  auto deck = testing_helpers::shipped_deck("unit_tests/decks/compare_hmx_2d.xml.in");
  deck.sublist("Output").set("directory", test_output_path("species_consistency"));
  std::ostringstream log;
  auto sim = testing_helpers::run_deck_list(deck, log);
  const char* names[] = {"mass_fraction_hmx", "mass_fraction_fragments", "mass_fraction_intermediate_gases",
                         "mass_fraction_final_gases"};
  std::vector<double> sum;
  double largest = 0, reacted = 0;
  for (const char* name : names) {
    const auto y = testing_helpers::samples(*sim, name).value;
    if (sum.empty()) sum.assign(y.size(), 0.0);
    for (size_t c = 0; c < y.size(); ++c) {
      sum[c] += y[c];
      largest = std::max(largest, y[c]);
    }
    if (std::string(name) == "mass_fraction_final_gases") reacted = *std::max_element(y.begin(), y.end());
  }
  ASSERT_FALSE(sum.empty());
  double worst = 0;
  for (double s : sum) worst = std::max(worst, std::fabs(s - 1));
  // Each cell's fractions are its rho Y_i over rho after 40 steps of round-off: 1e-12.
  EXPECT_LT(worst, 1e-12);
  EXPECT_LE(largest, 1 + 1e-12);
  // The deck must react for this to test anything: its hot quadrant burns to final gases.
  EXPECT_GT(reacted, 0.5);
}
