// Equations of state (kernels/eos; Nassauer, Liedke & Kuna 2016, Eq. 17, doi 10.1007/s40571-015-0097-9):
//   Tait   p = B((ρ/ρ0)^χ − 1),   linear  p = c²(ρ − ρ0),   c² = χB/ρ0.
// Every member of kernels::EquationsOfState: zero pressure at the reference density, tension below it,
// c² = dp/dρ at ρ0 by finite difference, and the paper's PEG300 speed of sound. Tait against its closed form
// (long double std::pow) at χ = 1, 7 and a generic χ; the linear EOS is Tait's tangent at ρ0 with the
// quadratic remainder ½ p''(ρ0) δρ².
#include <gtest/gtest.h>

#include <boost/mp11.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "kernels/registry.hpp"

namespace demsph::verification {
namespace {

namespace k = demsph::kernels;
namespace mp = boost::mp11;
using Params = k::TaitEos::Params;

// The paper's PEG300 (method.md §5) and a water-like stiff fluid (χ = 7, Monaghan 1994).
const Params kPeg300{1130.0, 1e7, 1.0};
const Params kWaterLike{1000.0, 1e5, 7.0};
constexpr double kEps = std::numeric_limits<double>::epsilon();

template <class T>
std::string registryName() {
  if constexpr (mp::mp_is_list<T>::value) {
    std::string s;
    mp::mp_for_each<mp::mp_transform<mp::mp_identity, T>>([&](auto tag) {
      s += (s.empty() ? "" : "_") + std::string(k::nameOf<typename decltype(tag)::type>());
    });
    return s;
  } else {
    return std::string(k::nameOf<T>());
  }
}
struct RegistryNames {
  template <class T>
  static std::string GetName(int) {
    return registryName<T>();
  }
};

template <class T>
class EquationOfState : public ::testing::Test {};
using EosScalarTypes =
    mp::mp_rename<mp::mp_product<mp::mp_list, k::EquationsOfState, k::Scalars>, ::testing::Types>;
TYPED_TEST_SUITE(EquationOfState, EosScalarTypes, RegistryNames);

// p(ρ0) = 0 (exactly: (ρ0/ρ0)^χ = 1 and ρ0 − ρ0 = 0 are exact; tolerance 4 ε B for an implementation that
// rounds ρ/ρ0), p < 0 below ρ0 (tension) and p > 0 above, strictly increasing (a stable, compressible fluid).
TYPED_TEST(EquationOfState, VanishesAtReferenceDensityAndIncreasesThroughIt) {
  using Eos = mp::mp_first<TypeParam>;
  using Real = mp::mp_second<TypeParam>;
  const double eps = std::numeric_limits<Real>::epsilon();
  for (const Params& p : {kPeg300, kWaterLike}) {
    EXPECT_NEAR(double(Eos::pressure(p, Real(p.rho0))), 0.0, 4 * eps * p.B);
    Real previous = Eos::pressure(p, Real(0.9 * p.rho0));
    int nonIncreasing = 0;
    for (int i = 1; i <= 200; ++i) {
      const Real rho = Real(p.rho0 * (0.9 + 0.2 * i / 200.0));
      const Real pr = Eos::pressure(p, rho);
      if (!(pr > previous)) ++nonIncreasing;
      previous = pr;
    }
    EXPECT_EQ(nonIncreasing, 0) << "χ = " << p.chi;
    EXPECT_LT(Eos::pressure(p, Real(0.99 * p.rho0)), Real(0)) << "χ = " << p.chi;
    EXPECT_GT(Eos::pressure(p, Real(1.01 * p.rho0)), Real(0)) << "χ = " << p.chi;
  }
}

// The speed of sound is the slope of the EOS at ρ0: c² = dp/dρ, by a central difference with δρ = 1e-3 ρ0
// (double) / 3e-2 ρ0 (float). Truncation: Tait p''' δρ²/6 relative to c² is (χ−1)(χ−2)(δρ/ρ0)²/6 <= 5e-6 (χ =
// 7, double) and 4.5e-3 (float); rounding ε B/δρ relative to c² is ε ρ0/(χ δρ) <= 2.2e-13 (double) and 4e-6
// (float). Tolerances 1e-5 (double) and 1e-2 (float) relative.
TYPED_TEST(EquationOfState, SoundSpeedSquaredIsSlopeAtReferenceDensity) {
  using Eos = mp::mp_first<TypeParam>;
  using Real = mp::mp_second<TypeParam>;
  const bool isDouble = std::is_same_v<Real, double>;
  const double rel = isDouble ? 1e-3 : 3e-2, tol = isDouble ? 1e-5 : 1e-2;
  for (const Params& p : {kPeg300, kWaterLike}) {
    const double drho = rel * p.rho0;
    const double slope =
        (double(Eos::pressure(p, Real(p.rho0 + drho))) - double(Eos::pressure(p, Real(p.rho0 - drho)))) /
        (2 * drho);
    const double c = Eos::soundSpeed(p);
    EXPECT_NEAR(slope / (c * c), 1.0, tol) << "χ = " << p.chi;
  }
}

// The paper's PEG300 (B = 1e7 Pa, ρ0 = 1130 kg/m³, χ = 1): c = sqrt(χB/ρ0) = 94.0721 m/s; method.md §5 quotes
// 94.07 (two decimals: tolerance 0.005 m/s). The closed form to 1e-15 relative (one correctly rounded sqrt).
TYPED_TEST(EquationOfState, SoundSpeedOfPaperFluid) {
  using Eos = mp::mp_first<TypeParam>;
  EXPECT_NEAR(Eos::soundSpeed(kPeg300), 94.07, 0.005);
  for (const Params& p : {kPeg300, kWaterLike}) {
    const double closed = std::sqrt(p.chi * p.B / p.rho0);
    EXPECT_NEAR(Eos::soundSpeed(p), closed, 1e-15 * closed) << "χ = " << p.chi;
  }
}

// Tait against B((ρ/ρ0)^χ − 1) evaluated with long double std::pow, at χ = 1, 7 (the special-cased paths) and
// χ = 3.5 (the general path), ρ/ρ0 in [0.8, 1.2]. The result's condition number is ~ χ (ρ/ρ0)^χ/|(ρ/ρ0)^χ −
// 1|: the absolute error is bounded by (χ + 4) ε B (ρ/ρ0)^χ (a few roundings of the ratio and the powers),
// tolerance twice that. Near ρ0 this is the cancellation of the form itself, not of the implementation.
template <class Real>
void expectTaitClosedForm(const Params& p) {
  const double eps = std::numeric_limits<Real>::epsilon();
  double worst = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const Real rho = Real(p.rho0 * (0.8 + 0.4 * i / 400.0));
    const long double ratio = static_cast<long double>(rho) / static_cast<long double>(p.rho0);
    const long double powered = std::pow(ratio, static_cast<long double>(p.chi));
    const long double expected = static_cast<long double>(p.B) * (powered - 1.0L);
    const double tol = 2 * (p.chi + 4) * eps * p.B * double(powered);
    const double err = std::abs(double(k::TaitEos::pressure(p, rho)) - double(expected));
    worst = std::max(worst, err / tol);
  }
  EXPECT_LE(worst, 1.0) << "χ = " << p.chi << " (worst error / tolerance)";
}
TEST(TaitEos, MatchesClosedFormAtChiOneSevenAndGeneric) {
  for (double chi : {1.0, 7.0, 3.5}) {
    expectTaitClosedForm<double>({1130.0, 1e7, chi});
    expectTaitClosedForm<float>({1130.0, 1e7, chi});
  }
  // Two hand values: χ = 1, ρ = 1.1 ρ0 → p = 0.1 B; χ = 7, ρ = 1.1 ρ0 → B (1.1⁷ − 1) = 0.9487171 B.
  EXPECT_NEAR(k::TaitEos::pressure(kPeg300, 1.1 * 1130.0), 1e6, 1e-9 * 1e6);
  EXPECT_NEAR(k::TaitEos::pressure(kWaterLike, 1100.0), 0.9487171 * 1e5, 1e-7 * 1e5);
}

// The linear EOS is Tait's tangent at ρ0: p_lin(ρ) = c²(ρ − ρ0) with c² = χB/ρ0 = Tait's dp/dρ(ρ0) (finite
// difference, δρ = 1e-4 ρ0: truncation (χ−1)(χ−2)(δρ/ρ0)²/6 = 5e-8, rounding ε ρ0/(χ δρ) = 3e-13; tolerance
// 1e-7 relative). The remainder p_Tait − p_lin = ½ p''(ρ0) δρ² (1 + (χ−2)δρ/(3ρ0) + …), p'' = χ(χ−1)B/ρ0²: at
// δρ = ±1e-3 ρ0 the next term is 1.7e-3 relative (χ = 7); tolerance 3e-3 relative. At χ = 1 Tait is linear
// and the two agree to round-off (a few roundings of O(B) values: tolerance 16 ε B).
TEST(LinearEos, IsTangentOfTaitAtReferenceDensity) {
  for (const Params& p : {kPeg300, kWaterLike}) {
    const double d = 1e-4 * p.rho0;
    const double taitSlope =
        (k::TaitEos::pressure(p, p.rho0 + d) - k::TaitEos::pressure(p, p.rho0 - d)) / (2 * d);
    const double linearSlope = k::LinearEos::pressure(p, p.rho0 + d) / d;
    EXPECT_NEAR(linearSlope / taitSlope, 1.0, 1e-7) << "χ = " << p.chi;
    EXPECT_NEAR(linearSlope / (p.chi * p.B / p.rho0), 1.0, 1e-12) << "χ = " << p.chi;
    for (double s : {-1.0, 1.0}) {
      const double drho = s * 1e-3 * p.rho0;
      const double remainder =
          k::TaitEos::pressure(p, p.rho0 + drho) - k::LinearEos::pressure(p, p.rho0 + drho);
      const double second = 0.5 * p.chi * (p.chi - 1) * p.B / (p.rho0 * p.rho0) * drho * drho;
      if (p.chi == 1.0) {
        EXPECT_NEAR(remainder, 0.0, 16 * kEps * p.B);
      } else {
        EXPECT_NEAR(remainder / second, 1.0, 3e-3) << "χ = " << p.chi << ", δρ = " << drho;
      }
    }
  }
  for (double rel : {-0.2, -0.01, 0.05, 0.2})
    EXPECT_NEAR(k::LinearEos::pressure(kPeg300, 1130.0 * (1 + rel)),
                k::TaitEos::pressure(kPeg300, 1130.0 * (1 + rel)), 16 * kEps * kPeg300.B);
}

// The hydrostatic initial density (fluid.initial_density "hydrostatic") balances gravity: ρ(0) = ρ0 and
// dp/dd = ρ g along the column, checked by a central difference of the EOS's own pressure at ρ(d ± δ), for
// every EOS, at χ = 1 (exponential), χ = 7 and a generic χ = 2.5, over columns compressing the fluid by up to
// 5 %. Step δ = 1e-3 of the column: the difference's truncation error (third derivative × δ²/6) relative to
// ρ g is of order (δ ρ g/B)² ≈ (5e-5)², its rounding ε B/(δ ρ g) ≤ 5e-12; tolerance 1e-8 relative.
TEST(EquationOfStateHydrostatic, DensityBalancesGravityDownTheColumn) {
  mp::mp_for_each<mp::mp_transform<mp::mp_identity, k::EquationsOfState>>([](auto tag) {
    using Eos = typename decltype(tag)::type;
    for (const Params& p : {kPeg300, kWaterLike, Params{1000.0, 1e6, 2.5}}) {
      EXPECT_EQ(Eos::hydrostaticDensity(p, 0.0), p.rho0) << Eos::name << ", χ = " << p.chi;
      const double gdMax = 0.05 * p.B / p.rho0;  // p(bottom) ≈ 5 % of B
      const double delta = 1e-3 * gdMax;
      for (double f : {0.1, 0.5, 1.0}) {
        const double gd = f * gdMax;
        const double rho = Eos::hydrostaticDensity(p, gd);
        const double dpdd = (Eos::pressure(p, Eos::hydrostaticDensity(p, gd + delta)) -
                             Eos::pressure(p, Eos::hydrostaticDensity(p, gd - delta))) /
                            (2 * delta);
        EXPECT_NEAR(dpdd / rho, 1.0, 1e-8) << Eos::name << ", χ = " << p.chi << ", g d = " << gd;
        EXPECT_GT(rho, p.rho0);
      }
    }
  });
}

// density() inverts pressure() (the dummy-particle coupling sets a wall particle's density from its
// extrapolated pressure): pressure(density(p)) = p over −0.9 B … +0.5 B for every EOS and χ, to round-off of
// the power (1e-12 of B); below the EOS's range (p ≤ −B for Tait) it is NaN, never a wrong density.
TEST(EquationOfStateInverse, DensityInvertsPressure) {
  mp::mp_for_each<mp::mp_transform<mp::mp_identity, k::EquationsOfState>>([](auto tag) {
    using Eos = typename decltype(tag)::type;
    for (const Params& p : {kPeg300, kWaterLike, Params{1000.0, 1e6, 2.5}}) {
      for (double f : {-0.9, -0.3, -1e-6, 0.0, 1e-6, 0.2, 0.5}) {
        const double pressure = f * p.B;
        const double rho = Eos::density(p, pressure);
        EXPECT_NEAR((Eos::pressure(p, rho) - pressure) / p.B, 0.0, 1e-12)
            << Eos::name << ", χ = " << p.chi << ", p/B = " << f;
      }
      EXPECT_EQ(Eos::density(p, 0.0), p.rho0);
    }
  });
  EXPECT_TRUE(std::isnan(k::TaitEos::density(kPeg300, -kPeg300.B)));
  EXPECT_TRUE(std::isnan(k::LinearEos::density(kPeg300, -2.0 * kPeg300.B)));
}

}  // namespace
}  // namespace demsph::verification
