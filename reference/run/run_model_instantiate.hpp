// runModel instantiated for every combination of the fluid registries (kernels/registry.hpp), generated from
// the lists: a table of the addresses of runModel<Kernel, Eos, Viscosity, Real> over
// Combinations<SmoothingKernels, EquationsOfState, Viscosities>. Taking a specialization's address
// instantiates its definition in this translation unit; the table has external linkage (one per scalar type,
// run_model_double.cpp and run_model_float.cpp, which compile in parallel), so the object file keeps every
// function it points to, and the dispatch in run_case.cpp and the tests that call runModel<…> link to them.
// A new member of a list is in the table with no edit here. (This relies on the Itanium C++ ABI, GCC's and
// Clang's: an implicitly instantiated function is emitted, with vague linkage, in every object that uses it.)
#pragma once

#include <array>
#include <type_traits>

#include "run/run_model_impl.hpp"

namespace demsph::run::detail {

/// The fluid axes instantiated for each scalar type.
using FluidCombinations =
    kernels::Combinations<kernels::SmoothingKernels, kernels::EquationsOfState, kernels::Viscosities>;
using RunModelFn = RunResult (*)(const FluidScene&, const RunOptions&);

template <class Real, class Kernel, class Eos, class Viscosity>
constexpr RunModelFn runModelAddress(boost::mp11::mp_list<Kernel, Eos, Viscosity>) {
  return &runModel<Kernel, Eos, Viscosity, Real>;
}
/// The addresses of runModel<…, Real> over every fluid combination, in registry order.
template <class Real, class... Combination>
constexpr std::array<RunModelFn, sizeof...(Combination)> runModelTable(boost::mp11::mp_list<Combination...>) {
  return {runModelAddress<Real>(Combination{})...};
}
template <class Real>
using RunModelTable = decltype(runModelTable<Real>(FluidCombinations{}));

// One instantiation TU per scalar type, so that they compile in parallel: a new scalar type needs its own
// run_model_<type>.cpp and run_coupled_<type>.cpp (three lines each, like the double ones).
static_assert(
    std::is_same_v<kernels::Scalars, boost::mp11::mp_list<double, float>>,
    "kernels::Scalars changed: add run_model_<type>.cpp and run_coupled_<type>.cpp for the new type");

}  // namespace demsph::run::detail
