// A three-phase deck the Materials tests share: an HMX crystal below y = 50 um with a round
// pore cut out, Estane above moving down at 500 m/s, and a gas filling the pore; the
// HMX-Estane pair is bonded with 50 MPa, HMX-gas unbonded. 32 x 32 cells of 3.125 um.
#pragma once
#include "deck_builder.hpp"

namespace testing_helpers {

inline DeckBuilder three_phase_deck(const std::string& name) {
  auto d = small_deck(name);
  d.set("Mesh/x_max", 1e-4).set("Mesh/y_max", 1e-4).set("Time/end_time", 1e-9);
  d.set("Geometry/below/type", "half_plane").set("Geometry/below/y", 5e-5);
  d.set("Geometry/pore/type", "circle").set("Geometry/pore/x", 5e-5).set("Geometry/pore/y", 2.5e-5).set("Geometry/pore/radius", 1e-5);
  d.set("Geometry/crystal/type", "difference").set("Geometry/crystal/of", "below, pore");
  d.set("Geometry/above/type", "half_plane").set("Geometry/above/y", 5e-5).set("Geometry/above/normal_y", -1.0);
  d.set("Materials/hmx/region", "crystal")
      .set("Materials/hmx/eos", "hmx_birch_murnaghan")
      .set("Materials/hmx/thermal", "hmx_cp_table")
      .set("Materials/hmx/strength", "elastic_plastic")
      .set("Materials/hmx/chemistry", "tarver")
      .set("Materials/hmx/Initial Condition/Uniform/density", 1900.0)
      .set("Materials/hmx/Initial Condition/Uniform/pressure", 0.0);
  d.set("Materials/estane/region", "above")
      .set("Materials/estane/eos", "us_up")
      .set("Materials/estane/cv", 2076.0)
      .set("Materials/estane/reference_temperature", 298.14)
      .set("Materials/estane/strength", "maxwell")
      .set("Materials/estane/Initial Condition/Uniform/density", 1190.0)
      .set("Materials/estane/Initial Condition/Uniform/pressure", 0.0)
      .set("Materials/estane/Initial Condition/Uniform/velocity_y", -500.0);
  d.set("Materials/gas/region", "pore")
      .set("Materials/gas/Initial Condition/Uniform/density", 1.2)
      .set("Materials/gas/Initial Condition/Uniform/pressure", 1e5);
  d.set("Interfaces/grain_boundary/materials", "estane, hmx").set("Interfaces/grain_boundary/cohesive_strength", 5e7);
  d.set("Interfaces/pore_wall/materials", "hmx gas").set("Interfaces/pore_wall/bond", "unbonded");
  return d;
}

}  // namespace testing_helpers
