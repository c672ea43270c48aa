// Explicit instantiations of runCoupled for one scalar type: 3 kernels × 2 EOS × 3 wall couplings. The
// dispatch in run_case.cpp visits every combination, so a registry member missing here is a link error; the
// static_assert says so at compile time first.
#pragma once

#include "run/run_coupled_impl.hpp"

namespace demsph::run::detail {
static_assert(boost::mp11::mp_size<kernels::WallCouplings>::value == 3 &&
                  boost::mp11::mp_size<kernels::SmoothingKernels>::value == 3 &&
                  boost::mp11::mp_size<kernels::EquationsOfState>::value == 2,
              "a registry changed: list its new member in DEMSPH_INSTANTIATE_RUN_COUPLED");
}  // namespace demsph::run::detail

#define DEMSPH_RUN_COUPLED_ONE(K, E, W, R)                                                           \
  template demsph::run::RunResult demsph::run::runCoupled<demsph::kernels::K, demsph::kernels::E,  \
                                                          demsph::kernels::W, R>(                  \
      const demsph::run::CoupledScene&, const demsph::run::RunOptions&);
#define DEMSPH_RUN_COUPLED_WALL(K, E, R)              \
  DEMSPH_RUN_COUPLED_ONE(K, E, VirtualParticleWall, R) \
  DEMSPH_RUN_COUPLED_ONE(K, E, WallIntegral, R)        \
  DEMSPH_RUN_COUPLED_ONE(K, E, DummyParticleWall, R)
#define DEMSPH_RUN_COUPLED_EOS(K, R)     \
  DEMSPH_RUN_COUPLED_WALL(K, TaitEos, R) \
  DEMSPH_RUN_COUPLED_WALL(K, LinearEos, R)
#define DEMSPH_INSTANTIATE_RUN_COUPLED(R)  \
  DEMSPH_RUN_COUPLED_EOS(CubicSpline, R)   \
  DEMSPH_RUN_COUPLED_EOS(QuinticSpline, R) \
  DEMSPH_RUN_COUPLED_EOS(WendlandC2, R)
