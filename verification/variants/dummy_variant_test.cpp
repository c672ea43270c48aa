// A variant is one header plus one registry line: the test-only kernel of dummy_kernel.hpp, appended to
// kernels::SmoothingKernels by DEMSPH_TEST_DUMMY_VARIANT (defined here for this translation unit alone, as
// the CMake option of that name defines it for the whole tree), reaches with no other edit
//   * the run instantiations: the product lists whose every member reference/run/*_instantiate.hpp
//     instantiates (fluid: kernel × EOS × viscosity; coupled: kernel × EOS × wall coupling), and the
//     registry's concept checks (kernels/registry.hpp: a SmoothingKernel, and a kernel every contact-law wall
//     coupling accepts);
//   * the typed property suites, whose type lists are mp_rename<kernels::SmoothingKernels, ::testing::Types>;
//   * the benchmark rows (benchmarks/sph_bench.cpp: Combinations<SmoothingKernels, Scalars>);
//   * the case format: byName finds it by its JSON name, and the error for an unknown name lists it.
// Its physics against its closed form, W_dummy(r, h) = W_cubic(r, 1.25 h). This TU links nothing whose layout
// depends on the lists (no run or case library), so its longer list cannot clash with the other objects'.
#ifndef DEMSPH_TEST_DUMMY_VARIANT
#define DEMSPH_TEST_DUMMY_VARIANT
#endif

#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/mp11.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

#include "kernels/registry.hpp"
#include "run/run_coupled_instantiate.hpp"
#include "run/run_model_instantiate.hpp"

namespace demsph::verification {
namespace {

namespace k = demsph::kernels;
namespace mp = boost::mp11;

static_assert(mp::mp_contains<k::SmoothingKernels, DummyKernel>::value,
              "the registry line did not append it");
static_assert(
    mp::mp_contains<run::detail::FluidCombinations,
                    mp::mp_list<DummyKernel, k::TaitEos, k::MorrisViscosity>>::value &&
        mp::mp_contains<run::detail::FluidCombinations,
                        mp::mp_list<DummyKernel, k::LinearEos, k::ArtificialViscosityLiggghts>>::value,
    "not in the fluid instantiations");
static_assert(mp::mp_size<run::detail::FluidCombinations>::value ==
                  4 * mp::mp_size<k::EquationsOfState>::value * mp::mp_size<k::Viscosities>::value,
              "the fluid instantiations are not the full product");
static_assert(mp::mp_contains<run::detail::CoupledCombinations,
                              mp::mp_list<DummyKernel, k::TaitEos, k::VirtualParticleWall>>::value &&
                  mp::mp_contains<run::detail::CoupledCombinations,
                                  mp::mp_list<DummyKernel, k::LinearEos, k::DummyParticleWall>>::value,
              "not in the coupled instantiations");
static_assert(std::tuple_size_v<run::detail::RunModelTable<float>> ==
                  mp::mp_size<run::detail::FluidCombinations>::value,
              "the instantiation table does not cover the list");
static_assert(std::is_same_v<mp::mp_rename<k::SmoothingKernels, ::testing::Types>,
                             ::testing::Types<k::CubicSpline, k::QuinticSpline, k::WendlandC2, DummyKernel>>,
              "not in the typed suites' type list");
static_assert(
    mp::mp_contains<k::Combinations<k::SmoothingKernels, k::Scalars>, mp::mp_list<DummyKernel, float>>::value,
    "not in the benchmark rows");
static_assert(k::WallContactLaw<k::WallIntegral, DummyKernel> &&
                  k::WallContactLaw<k::VirtualParticleWall, DummyKernel>,
              "a contact-law wall coupling does not accept it");

TEST(DummyVariant, IsFoundByItsJsonNameAndListedWhenANameIsWrong) {
  EXPECT_TRUE(
      std::holds_alternative<mp::mp_identity<DummyKernel>>(k::byName<k::SmoothingKernels>("dummy_kernel")));
  EXPECT_EQ(k::names<k::SmoothingKernels>().back(), "dummy_kernel");
  try {
    (void)k::byName<k::SmoothingKernels>("dumy_kernel");
    ADD_FAILURE() << "byName accepted a wrong name";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"dummy_kernel\""), std::string::npos) << e.what();
  }
}

TEST(DummyVariant, IsTheCubicSplineStretchedByOneQuarterAndNormalised) {
  // W_dummy(r, h) = W_cubic(r, 1.25 h) and the same for dW/dr, in 1, 2 and 3 dimensions: the same arithmetic
  // regrouped (1e-14 relative). Normalisation in 3D, 4π ∫ r² W dr = 1, by Gauss–Kronrod (1e-12; the
  // integrand is a piecewise cubic, split at its knot r = 1.25 h).
  const double h = 1.5e-6;
  for (int dim : {1, 2, 3})
    for (double r : {0.0, 0.3e-6, 1.1e-6, 1.9e-6, 2.6e-6, 3.7e-6, 3.76e-6}) {
      const double w = k::kernelW<k::CubicSpline>(r, 1.25 * h, dim);
      EXPECT_NEAR(k::kernelW<DummyKernel>(r, h, dim), w,
                  1e-14 * k::kernelW<k::CubicSpline>(0.0, 1.25 * h, dim));
      const double g = k::kernelDWdr<k::CubicSpline>(r, 1.25 * h, dim);
      EXPECT_NEAR(k::kernelDWdr<DummyKernel>(r, h, dim), g,
                  1e-14 * std::abs(k::kernelDWdr<k::CubicSpline>(1.25 * h, 1.25 * h, dim)));
    }
  auto shell = [&](double r) { return 4.0 * std::numbers::pi * r * r * k::kernelW<DummyKernel>(r, h); };
  using GK = boost::math::quadrature::gauss_kronrod<double, 31>;
  const double integral =
      GK::integrate(shell, 0.0, 1.25 * h, 0, 1e-15) + GK::integrate(shell, 1.25 * h, 2.5 * h, 0, 1e-15);
  EXPECT_NEAR(integral, 1.0, 1e-12);
  EXPECT_EQ(DummyKernel::support, 2.5);
}

}  // namespace
}  // namespace demsph::verification
