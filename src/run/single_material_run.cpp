// One material filling the domain: the HydroSolver and what the outputs read of its pack.
#include "run/single_material_run.hpp"

#include <mpi.h>

#include <stdexcept>

#include "ic/set_initial_state.hpp"
#include "reduce/reaction_totals.hpp"
#include "reduce/totals.hpp"
#include "mesh/cell_centres_of.hpp"
#include "mesh/patch_costs.hpp"

namespace pbxshock {

SingleMaterialRun::SingleMaterialRun(const RunConfig& config, Mesh& mesh)
    : config_(config),
      mesh_(mesh),
      solver_(mesh, config.material, config.scheme, config.time.cfl, config.time.max_dt),
      field_list_(output_fields(config.material)) {
  const auto& s = mesh.shape();
  output_fields_ = Pack5("output_fields", mesh.num_local(), int(field_list_.size()), s.total(2), s.total(1), s.total(0));
}

void SingleMaterialRun::set_initial_state() {
  pbxshock::set_initial_state(config_.initial, config_.material, mesh_.shape(), cell_centres_of(mesh_), solver_.conserved());
}

std::vector<PackField> SingleMaterialRun::compute_output_fields() {
  pbxshock::compute_output_fields(config_.material, mesh_.shape(), solver_.conserved(), output_fields_);
  std::vector<PackField> fields;
  for (int f = 0; f < int(field_list_.size()); ++f) fields.push_back({field_list_[f].name, output_fields_, f});
  return fields;
}

void SingleMaterialRun::sample_cells(const IntView2& cells, const RealView2& values) {
  gather_output_fields(config_.material, solver_.conserved(), cells, values);
}

std::vector<std::string> SingleMaterialRun::history_columns() const {
  std::vector<std::string> c = common_history_columns();
  for (const auto& h : hotspot_history_columns(config_.output.hotspot_temperatures)) c.push_back(h);
  return c;
}

std::vector<double> SingleMaterialRun::history_values() {
  ConservedTotals local = conserved_totals(mesh_.shape(), solver_.conserved(), mesh_.cell_volume()), total{};
  MPI_Reduce(local.data(), total.data(), int(total.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  const std::vector<double>& hot_T = config_.output.hotspot_temperatures;
  const ReactionTotals r = reaction_totals(config_.material, mesh_.shape(), solver_.conserved(), mesh_.cell_volume(),
                                           hotspot_thresholds(hot_T));
  double final_gas = 0, max_T = 0;
  std::vector<double> hot(r.hot_volume, r.hot_volume + hot_T.size()), hot_total(hot.size(), 0.0);
  MPI_Reduce(&r.final_gas_mass, &final_gas, 1, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(&r.max_temperature, &max_T, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  if (!hot.empty()) MPI_Reduce(hot.data(), hot_total.data(), int(hot.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  std::vector<double> v(total.begin(), total.end());
  v.push_back(final_gas);
  v.push_back(max_T);
  v.insert(v.end(), hot_total.begin(), hot_total.end());
  return v;
}

void SingleMaterialRun::adopt_regridded_state(const std::vector<CarriedPack>& state, long) {
  if (state.size() != 1) throw std::logic_error("SingleMaterialRun::adopt_regridded_state: one pack, the conserved state");
  Kokkos::deep_copy(solver_.conserved(), state[0].pack);  // same shape: both span this mesh's local patches
}

RefinementInputs SingleMaterialRun::refinement_inputs() {
  solver_.fill_ghosts(solver_.conserved(), true);
  RefinementInputs in;
  in.density = solver_.conserved();
  in.density_var = cons::density;
  return in;
}

std::vector<double> SingleMaterialRun::patch_costs(long steps) const {
  const std::vector<long> substeps = solver_.patch_chemistry_substeps();  // empty without chemistry
  std::vector<double> costs;
  for (int p = 0; p < mesh_.num_local(); ++p)
    costs.push_back(patch_cost(mesh_.shape().interior_cells(), substeps.empty() ? 0 : substeps[p], steps));
  return costs;
}

std::vector<PackField> SingleMaterialRun::checkpoint_fields() { return conserved_checkpoint_fields(solver_.conserved()); }

}  // namespace pbxshock
