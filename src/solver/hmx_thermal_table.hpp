// Tarver's Table A2 (SPEC §2.1): the c_p and conductivity points of the four HMX species, in SI.
#pragma once
#include "thermal/thermal_model.hpp"

namespace pbxshock {

// The cp_table thermal model with T0 = 298.15 K (e_th = 0 there, SPEC §2.1).
ThermalParams hmx_thermal_table();

}  // namespace pbxshock
