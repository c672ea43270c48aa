// runCoupled instantiated for every kernel × EOS × wall coupling of the registries (kernels/registry.hpp),
// one table per scalar type (run_coupled_double.cpp, run_coupled_float.cpp), generated from the lists as in
// run_model_instantiate.hpp: the table of the addresses of runCoupled<Kernel, Eos, Wall, Real> over
// Combinations<SmoothingKernels, EquationsOfState, WallCouplings> instantiates each of them in this
// translation unit and, having external linkage, keeps them in the object file. The DEM side is not
// multiplied in: makeDemSide (run_coupled_dem.cpp) turns the three DEM axes into a DemSide at run time.
#pragma once

#include <array>

#include "run/run_coupled_impl.hpp"
#include "run/run_model_instantiate.hpp"  // the scalar types' check

namespace demsph::run::detail {

/// The coupled run's fluid and wall axes, instantiated for each scalar type.
using CoupledCombinations =
    kernels::Combinations<kernels::SmoothingKernels, kernels::EquationsOfState, kernels::WallCouplings>;
using RunCoupledFn = RunResult (*)(const CoupledScene&, const RunOptions&);

template <class Real, class Kernel, class Eos, class Wall>
constexpr RunCoupledFn runCoupledAddress(boost::mp11::mp_list<Kernel, Eos, Wall>) {
  return &runCoupled<Kernel, Eos, Wall, Real>;
}
/// The addresses of runCoupled<…, Real> over every coupled combination, in registry order.
template <class Real, class... Combination>
constexpr std::array<RunCoupledFn, sizeof...(Combination)> runCoupledTable(
    boost::mp11::mp_list<Combination...>) {
  return {runCoupledAddress<Real>(Combination{})...};
}
template <class Real>
using RunCoupledTable = decltype(runCoupledTable<Real>(CoupledCombinations{}));

}  // namespace demsph::run::detail
