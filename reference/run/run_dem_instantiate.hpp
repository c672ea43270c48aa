// runDem instantiated for every detector × normal law × friction law of the DEM registries
// (kernels/registry.hpp), generated from the lists as in run_model_instantiate.hpp: the table of the
// addresses of runDem<Detector, Law, Friction> over Combinations<ContactDetectors, NormalLaws, FrictionLaws>
// (defined in run_dem.cpp, with external linkage) instantiates each of them there and keeps them in its
// object file.
#pragma once

#include <array>

#include "run/run_dem_impl.hpp"

namespace demsph::run::detail {

using DemCombinations =
    kernels::Combinations<kernels::ContactDetectors, kernels::NormalLaws, kernels::FrictionLaws>;
using RunDemFn = RunResult (*)(const DemScene&, const RunOptions&);

template <class Detector, class Law, class Friction>
constexpr RunDemFn runDemAddress(boost::mp11::mp_list<Detector, Law, Friction>) {
  return &runDem<Detector, Law, Friction>;
}
/// The addresses of runDem over every DEM combination, in registry order.
template <class... Combination>
constexpr std::array<RunDemFn, sizeof...(Combination)> runDemTable(boost::mp11::mp_list<Combination...>) {
  return {runDemAddress(Combination{})...};
}
using RunDemTable = decltype(runDemTable(DemCombinations{}));

}  // namespace demsph::run::detail
