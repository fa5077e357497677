// Output fields derived from the conserved state, in the order of output_field_names:
// density, velocity (3), pressure, specific internal energy, temperature, sound speed.
#pragma once
#include "core/patch_shape.hpp"
#include "eos/eos.hpp"

namespace pbxshock {

constexpr int num_output_fields = 8;
constexpr const char* output_field_names[num_output_fields] = {
    "density", "velocity_x", "velocity_y", "velocity_z", "pressure", "specific_internal_energy", "temperature", "sound_speed"};
constexpr const char* output_field_units[num_output_fields] = {"kg/m^3", "m/s", "m/s", "m/s", "Pa", "J/kg", "K", "m/s"};

// out is (patch, field, k, j, i) over the same shape as u; only interior cells are written.
void compute_output_fields(const EosParams& eos, const PatchShape& shape, const Pack5& u, const Pack5& out);

// Samples the output fields at listed cells: cells is (n, 4) = (local patch, k, j, i);
// values is (n, num_output_fields).
void gather_output_fields(const EosParams& eos, const Pack5& u, const IntView2& cells, const RealView2& values);

}  // namespace pbxshock
