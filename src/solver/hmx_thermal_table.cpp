// Table A2 of Tarver (SPEC §2.1) converted to SI: 1 cal/(g K) = 4184 J/(kg K) and
// 1 cal/(cm s K) = 418.4 W/(m K).
#include "solver/hmx_thermal_table.hpp"

namespace pbxshock {

ThermalParams hmx_thermal_table() {
  ThermalParams th;
  th.kind = ThermalKind::cp_table;
  th.T0 = 298.15;
  const double T_cp[6] = {293, 433, 533, 623, 773, 1273};
  // cal/(g K): HMX, fragments, intermediate gases, final gases.
  const double cp[4][6] = {{0.24, 0.34, 0.40, 0.46, 0.55, 0.55},
                           {0.22, 0.31, 0.36, 0.42, 0.50, 0.50},
                           {0.24, 0.27, 0.29, 0.31, 0.35, 0.42},
                           {0.27, 0.28, 0.29, 0.30, 0.31, 0.35}};
  const double T_k[4] = {293, 433, 533, 623};
  // cal/(cm s K).
  const double k[4][4] = {{1.23e-3, 9.7e-4, 8.1e-4, 7.0e-4},
                          {6.5e-4, 5.0e-4, 4.0e-4, 3.0e-4},
                          {1e-4, 1e-4, 1e-4, 1e-4},
                          {1e-4, 1e-4, 1e-4, 1e-4}};
  th.n_cp = 6;
  th.n_k = 4;
  for (int n = 0; n < 6; ++n) th.cp_T[n] = T_cp[n];
  for (int n = 0; n < 4; ++n) th.k_T[n] = T_k[n];
  for (int s = 0; s < 4; ++s) {
    for (int n = 0; n < 6; ++n) th.cp[s][n] = cp[s][n] * 4184.0;
    for (int n = 0; n < 4; ++n) th.kt[s][n] = k[s][n] * 418.4;
  }
  finalize_cp_table(th);
  return th;
}

}  // namespace pbxshock
