// Explicit instantiations of runModel over the registries (kernels/registry.hpp) for one scalar type. The
// dispatch in run_case.cpp visits every combination, so a registry member missing here is a link error;
// the static_asserts below say so at compile time first.
#pragma once

#include "run/run_model_impl.hpp"

namespace demsph::run::detail {
namespace mp = boost::mp11;
static_assert(mp::mp_size<kernels::SmoothingKernels>::value == 3 &&
                  mp::mp_size<kernels::EquationsOfState>::value == 2 &&
                  mp::mp_size<kernels::Viscosities>::value == 2 && mp::mp_size<kernels::Scalars>::value == 2,
              "a registry changed: list its new member in DEMSPH_INSTANTIATE_RUN_MODEL (run_model_instantiate.hpp)");
}  // namespace demsph::run::detail

#define DEMSPH_RUN_MODEL_ONE(K, E, V, R)                                                          \
  template demsph::run::RunResult demsph::run::runModel<demsph::kernels::K, demsph::kernels::E, \
                                                        demsph::kernels::V, R>(                 \
      const demsph::run::FluidScene&, const demsph::run::RunOptions&);
#define DEMSPH_RUN_MODEL_VISC(K, E, R)                   \
  DEMSPH_RUN_MODEL_ONE(K, E, MorrisViscosity, R)         \
  DEMSPH_RUN_MODEL_ONE(K, E, ArtificialViscosityLiggghts, R)
#define DEMSPH_RUN_MODEL_EOS(K, R)         \
  DEMSPH_RUN_MODEL_VISC(K, TaitEos, R)     \
  DEMSPH_RUN_MODEL_VISC(K, LinearEos, R)
#define DEMSPH_INSTANTIATE_RUN_MODEL(R)  \
  DEMSPH_RUN_MODEL_EOS(CubicSpline, R)   \
  DEMSPH_RUN_MODEL_EOS(QuinticSpline, R) \
  DEMSPH_RUN_MODEL_EOS(WendlandC2, R)
