// Output fields derived from the conserved state. Every material has the first eight
// (density, velocity x/y/z, pressure, specific internal energy, temperature, sound speed);
// a solid adds its deviatoric stress components and the von Mises stress, a reactive
// material its four mass fractions. output_fields() lists them in order.
#pragma once
#include <string>
#include <vector>

#include "core/patch_shape.hpp"
#include "material/material.hpp"

namespace pbxshock {

constexpr int max_output_fields = 8 + 7 + tarver_species;

struct OutputField {
  std::string name, unit;
};

// The fields of a material, in the order the kernels write them.
std::vector<OutputField> output_fields(const MaterialModel& m);

// out is (patch, field, k, j, i) over the same shape as u; only interior cells are written.
void compute_output_fields(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const Pack5& out);

// Samples the output fields at listed cells: cells is (n, 4) = (local patch, k, j, i);
// values is (n, number of fields).
void gather_output_fields(const MaterialModel& m, const Pack5& u, const IntView2& cells, const RealView2& values);

}  // namespace pbxshock
