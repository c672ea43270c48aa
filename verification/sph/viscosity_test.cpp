// Viscous pair terms (kernels/viscosity): Morris et al. 1997 (Nassauer, Liedke & Kuna 2016, Eqs. 18–19) and
// Monaghan's artificial viscosity in the LIGGGHTS form. Every member of kernels::Viscosities:
//   * Newton's third law pair by pair: m_a a_a(a←b) + m_b a_b(b←a) = 0, the Pair built both ways;
//   * dissipation: m_a a_a·v_ab <= 0 (the pair's kinetic energy in the centre-of-mass frame never grows);
//   * the continuum shear viscosity of the pair term (3D quadrature of the pair stress in simple shear)
//   equals
//     kinematicViscosity() times the regularisation factor R of the 0.01 h² term (1D quadrature);
//   * on the paper's lattice (h = 1.5 l) the pair stress gives kinematicViscosity() to the lattice's
//   accuracy.
// Then the specific forms: Morris linear in and along v_ab, against hand values; the artificial form zero for
// receding pairs, along r_ab for approaching ones, against hand values, ν = α h c/20.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/mp11.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "kernels/registry.hpp"
#include "kernels/smoothing/kernel.hpp"

namespace demsph::verification {
namespace {

namespace k = demsph::kernels;
namespace mp = boost::mp11;
using Vec = Eigen::Vector3d;
using Pair = k::MorrisViscosity::Pair<double>;
using std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// The paper's PEG300 at l = 1 µm, h = 1.5 l (method.md §5), cubic spline.
constexpr double kRho = 1130.0, kEta = 0.09, kSpacing = 1e-6, kH = 1.5e-6, kC = 94.07;
constexpr double kMass = kRho * kSpacing * kSpacing * kSpacing;

template <class V>
typename V::Params paperParams() {
  typename V::Params p;
  if constexpr (std::is_same_v<V, k::MorrisViscosity>) {
    p.eta = kEta;
  } else {
    p.alpha = 1.0;
    p.beta = 0.5;  // β ≠ 0 so that the quadratic term is covered by the pair-symmetry tests
  }
  return p;
}
/// The linear (shear-viscosity) part only: β = 0.
template <class V>
typename V::Params linearParams() {
  typename V::Params p = paperParams<V>();
  if constexpr (!std::is_same_v<V, k::MorrisViscosity>) p.beta = 0.0;
  return p;
}

Pair makePair(double mb, double rhoA, double rhoB, const Vec& rab, const Vec& vab, double h = kH,
              double c = kC) {
  const double r = rab.norm();
  return Pair{mb, rhoA, rhoB, rab, vab, r, k::kernelDWdr<k::CubicSpline>(r, h), h, c};
}
/// The same pair seen from b: r_ba = −r_ab, v_ba = −v_ab, densities swapped, the mass of a.
Pair reversed(const Pair& p, double ma) {
  return Pair{ma, p.rhoB, p.rhoA, Vec(-p.rab), Vec(-p.vab), p.r, p.dWdr, p.h, p.c};
}

template <class T>
std::string registryName() {
  return std::string(k::nameOf<T>());
}
struct RegistryNames {
  template <class T>
  static std::string GetName(int) {
    return registryName<T>();
  }
};

/// Random pairs at the paper's scale: separations in (0.05, 2) h in random directions, velocities up to 1
/// m/s, densities within ±3 % of ρ0, masses within a factor 2 of ρ0 l³.
struct RandomPair {
  Pair ab;
  double ma;
};
std::vector<RandomPair> randomPairs(int n, bool equalMasses) {
  std::mt19937_64 rng(20160097);
  auto uniform = [&](double a, double b) { return a + (b - a) * double(rng() >> 11) * 0x1.0p-53; };
  auto direction = [&]() {
    const double z = uniform(-1, 1), phi = uniform(0, 2 * pi), s = std::sqrt(1 - z * z);
    return Vec(s * std::cos(phi), s * std::sin(phi), z);
  };
  std::vector<RandomPair> out;
  for (int i = 0; i < n; ++i) {
    const double ma = equalMasses ? kMass : kMass * uniform(0.5, 2.0);
    const double mb = equalMasses ? kMass : kMass * uniform(0.5, 2.0);
    const Vec rab = uniform(0.05, 2.0) * kH * direction();
    const Vec vab = uniform(0.0, 1.0) * direction();
    out.push_back({makePair(mb, kRho * uniform(0.97, 1.03), kRho * uniform(0.97, 1.03), rab, vab), ma});
  }
  return out;
}

template <class V>
class ViscousPairTerm : public ::testing::Test {};
using ViscosityTypes = mp::mp_rename<k::Viscosities, ::testing::Types>;
TYPED_TEST_SUITE(ViscousPairTerm, ViscosityTypes, RegistryNames);

// m_a a_a + m_b a_b = 0 for the pair evaluated from both ends: with equal masses a_a = −a_b. Both terms are
// products of the same few factors in another order: relative round-off ~ 8 ε of |m a|; tolerance 16 ε.
// Representative: 30–70 % of the random pairs approach (the artificial term acts on those only).
TYPED_TEST(ViscousPairTerm, ConservesMomentumPairByPair) {
  using V = TypeParam;
  const auto params = paperParams<V>();
  for (bool equal : {true, false}) {
    int approaching = 0, nonZero = 0;
    const auto pairs = randomPairs(2000, equal);
    for (const RandomPair& rp : pairs) {
      const Vec aA = V::acceleration(params, rp.ab);
      const Vec aB = V::acceleration(params, reversed(rp.ab, rp.ma));
      const Vec momentum = rp.ma * aA + rp.ab.mb * aB;
      EXPECT_LE(momentum.norm(), 16 * kEps * rp.ma * aA.norm()) << "equal masses: " << equal;
      if (equal) {
        EXPECT_LE((aA + aB).norm(), 16 * kEps * aA.norm());
      }
      approaching += rp.ab.vab.dot(rp.ab.rab) < 0;
      nonZero += aA.norm() > 0;
    }
    EXPECT_GE(approaching, 600);
    EXPECT_LE(approaching, 1400);
    EXPECT_GE(nonZero, approaching);  // every approaching pair feels a force (both forms)
  }
}

// d/dt of the pair's kinetic energy, m_a a_a·v_a + m_b a_b·v_b = m_a a_a·v_ab, is never positive: a viscous
// term only dissipates (sign test, exact; plus strictly negative for approaching pairs, which both forms
// damp).
TYPED_TEST(ViscousPairTerm, DissipatesRelativeKineticEnergy) {
  using V = TypeParam;
  const auto params = paperParams<V>();
  int gaining = 0, approachingUndamped = 0;
  for (const RandomPair& rp : randomPairs(2000, false)) {
    const double power = rp.ma * V::acceleration(params, rp.ab).dot(rp.ab.vab);
    if (power > 0) ++gaining;
    if (rp.ab.vab.dot(rp.ab.rab) < 0 && !(power < 0)) ++approachingUndamped;
  }
  EXPECT_EQ(gaining, 0);
  EXPECT_EQ(approachingUndamped, 0);
}

/// The regularisation factor R = ∫ r³ W'(r) r²/(r² + 0.01h²) dr / ∫ r³ W'(r) dr of the cubic spline (both
/// terms
// regularise r² by 0.01 h²): the continuum viscosity of the pair term is kinematicViscosity() · R.
double regularisationFactor(double h) {
  auto piecewise = [&](auto g) {
    using GK = boost::math::quadrature::gauss_kronrod<double, 61>;
    return GK::integrate(g, 0.0, h, 10, 1e-14) + GK::integrate(g, h, 2 * h, 10, 1e-14);
  };
  const double eta2 = 0.01 * h * h;
  const double num = piecewise(
      [&](double r) { return std::pow(r, 5) * k::kernelDWdr<k::CubicSpline>(r, h) / (r * r + eta2); });
  const double den =
      piecewise([&](double r) { return std::pow(r, 3) * k::kernelDWdr<k::CubicSpline>(r, h); });
  return num / den;
}

/// Pair acceleration of a at x_a = 0 from b at x_b = s in the simple shear v = γ̇ y x̂ (so v_ab = −γ̇ s_y x̂).
template <class V>
Vec shearPairAcceleration(const typename V::Params& p, const Vec& s, double shearRate) {
  return V::acceleration(p, makePair(kMass, kRho, kRho, Vec(-s), Vec(-shearRate * s.y(), 0.0, 0.0)));
}

// Simple shear v = γ̇ y x̂: the shear stress carried by the pairs across a plane y = const is
//   σ_xy = (1/2V) Σ_pairs s_y F_x  →  ν = σ_xy/(ρ γ̇) = (1/(2 γ̇ l³)) ∫ s_y a_x(s) d³s   (a computed with m_b =
//   ρ l³).
// Continuum: a 3D product quadrature of the pair term — radial composite Gauss between the kernel's knots,
// Gauss in cos θ (the integrand is a polynomial of degree <= 4 in it: exact), Gauss in φ on the four
// quadrants where s_x s_y keeps its sign (the artificial term switches there). Expected:
// kinematicViscosity()·R; for Morris ν = η/ρ, for the artificial form α h c/20 (Monaghan's α h c/10 in 3D,
// halved because only approaching pairs act). Tolerance 1e-9 relative: quadrature of smooth pieces, measured
// agreement ~1e-15.
TYPED_TEST(ViscousPairTerm, ContinuumShearViscosityMatchesKinematicViscosity) {
  using V = TypeParam;
  const auto params = linearParams<V>();
  const double shearRate = 5e5;  // [1/s], the paper's 0.5 µs⁻¹
  const double volume = kSpacing * kSpacing * kSpacing;
  using GaussMu = boost::math::quadrature::gauss<double, 5>;  // exact to degree 9
  using GaussPhi =
      boost::math::quadrature::gauss<double, 10>;  // per quadrant, on cos²φ sin²φ-type integrands
  auto angular = [&](double r) {
    double sum = 0;
    for (int quadrant = 0; quadrant < 4; ++quadrant) {
      sum += GaussPhi::integrate(
          [&](double phi) {
            return GaussMu::integrate(
                [&](double mu) {
                  const double st = std::sqrt(1 - mu * mu);
                  const Vec s = r * Vec(st * std::cos(phi), st * std::sin(phi), mu);
                  return s.y() * shearPairAcceleration<V>(params, s, shearRate).x();
                },
                -1.0, 1.0);
          },
          quadrant * pi / 2, (quadrant + 1) * pi / 2);
    }
    return r * r * sum;
  };
  // Radial: composite 10-point Gauss on 8 panels per kernel piece ([0, h], [h, 2h]); the integrand is
  // analytic on each panel (its nearest singularity, r = ±0.1 i h from the regularisation, is far off the
  // real panels except the first, where the integrand is O(r⁴) and contributes ~1e-5 of the total): relative
  // error < 1e-12.
  using GaussR = boost::math::quadrature::gauss<double, 10>;
  double integral = 0;
  for (int panel = 0; panel < 16; ++panel)
    integral += GaussR::integrate(angular, panel * kH / 8, (panel + 1) * kH / 8);
  const double nu = integral / (2 * shearRate * volume);
  const double R = regularisationFactor(kH);
  const double nominal = V::kinematicViscosity(params, kRho, kH, kC);
  std::printf(
      "[continuum viscosity] %-20s ν = %.6e m²/s, kinematicViscosity = %.6e, R = %.6f, ratio/R − 1 = %.2e\n",
      std::string(V::name).c_str(), nu, nominal, R, nu / (nominal * R) - 1);
  EXPECT_NEAR(nu / (nominal * R), 1.0, 1e-9);
  if constexpr (std::is_same_v<V, k::MorrisViscosity>) {
    // And kinematicViscosity() itself against ν = η/ρ0 by hand for PEG300: 0.09 Pa s / 1130 kg/m³ =
    // 7.964602e-5 m²/s (method.md §5 quotes 7.965e-5); half a unit of the 7th digit.
    EXPECT_NEAR(nominal, 7.964602e-5, 0.5e-11);
  }
  EXPECT_NEAR(R, 0.985, 0.015);  // the regularisation costs about 1 % (R = 0.9902): R in (0.97, 1)
}

// The same pair stress summed over a simple cubic lattice (spacing l, h = 1.5 l): ν_lattice = (1/2γ̇) Σ_s s_y
// a_x(s). It differs from the continuum value by the lattice's anisotropy (the fourth moments Σ s_x² s_y² ≠
// isotropic): measured +1.1 % (Morris) and −3.1 % (artificial) relative to kinematicViscosity()·R; tolerance
// 5 %, which a factor-2 error in kinematicViscosity (e.g. α h c/10) fails by far.
TYPED_TEST(ViscousPairTerm, LatticeShearViscosityMatchesKinematicViscosity) {
  using V = TypeParam;
  const auto params = linearParams<V>();
  const double shearRate = 5e5;
  double sum = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int m = -3; m <= 3; ++m) {
        if (i * i + j * j + m * m == 0) continue;
        const Vec s = kSpacing * Vec(i, j, m);
        sum += s.y() * shearPairAcceleration<V>(params, s, shearRate).x();
      }
  const double nu = sum / (2 * shearRate);
  const double expected = V::kinematicViscosity(params, kRho, kH, kC) * regularisationFactor(kH);
  std::printf("[lattice viscosity] %-20s ν_lattice / (kinematicViscosity·R) − 1 = %+.4f\n",
              std::string(V::name).c_str(), nu / expected - 1);
  EXPECT_NEAR(nu / expected, 1.0, 0.05);
}

// ====================================================================================== Morris specifics
// Morris is linear in v_ab and along it: a(αv₁ + βv₂) = α a(v₁) + β a(v₂) (round-off 8 ε of the magnitudes)
// and |a × v̂| <= 4 ε |a| (a scalar times v_ab).
TEST(MorrisViscosity, IsLinearInAndAlongRelativeVelocity) {
  const k::MorrisViscosity::Params p{kEta};
  for (const RandomPair& rp : randomPairs(500, false)) {
    const Vec v1 = rp.ab.vab, v2(0.3, -0.7, 0.2);
    Pair a = rp.ab, b = rp.ab, c = rp.ab;
    b.vab = v2;
    c.vab = 2.5 * v1 - 1.5 * v2;
    const Vec a1 = k::MorrisViscosity::acceleration(p, a), a2 = k::MorrisViscosity::acceleration(p, b);
    const Vec combined = k::MorrisViscosity::acceleration(p, c);
    EXPECT_LE((combined - (2.5 * a1 - 1.5 * a2)).norm(), 8 * kEps * (2.5 * a1.norm() + 1.5 * a2.norm()));
    if (v1.norm() > 0) {
      EXPECT_LE(a1.cross(v1.normalized()).norm(), 4 * kEps * a1.norm());
    }
  }
}

// One pair by hand. (1) Round numbers: m_b = 1, ρ_a = 2, ρ_b = 4, η = 0.5, r_ab = (3, 4, 0) (r = 5), dW/dr =
// −0.2, h = 10 (0.01 h² = 1): a = 1·(0.5 + 0.5)·5·(−0.2)/(2·4·(25 + 1)) v_ab = −v_ab/208. (2) The paper's Eq.
// 19 with Morris's regularisation, PEG300 at l = 1 µm, cubic spline, r = 1.2 µm (q = 0.8, f'(q) = −3q
// + 2.25q² = −0.96):
//   a = m_b (η_a + η_b) v_ab (∂W/∂q)/(ρ_a ρ_b h r) · r²/(r² + 0.01 h²),  ∂W/∂q = f'(q)/(π h³);
// evaluated separately (Python, double): scalar −7854496.291630298 s⁻¹. Tolerance 1e-13 relative (a dozen
// roundings on either side).
TEST(MorrisViscosity, MatchesHandEvaluatedPair) {
  const k::MorrisViscosity::Params round{0.5};
  const Pair simple{1.0, 2.0, 4.0, Vec(3, 4, 0), Vec(1, -2, 2), 5.0, -0.2, 10.0, 1.0};
  const Vec a = k::MorrisViscosity::acceleration(round, simple);
  const Vec expected = -Vec(1, -2, 2) / 208.0;
  EXPECT_LE((a - expected).norm(), 1e-15 * expected.norm());

  const k::MorrisViscosity::Params peg{kEta};
  const Vec vab(0.3, -0.1, 0.05);
  const Pair paper = makePair(kMass, 1130.0, 1135.0, Vec(0.72e-6, 0.96e-6, 0.0), vab);
  const Vec aPaper = k::MorrisViscosity::acceleration(peg, paper);
  const Vec handPaper = -7854496.291630298 * vab;
  EXPECT_LE((aPaper - handPaper).norm(), 1e-13 * handPaper.norm());
}

TEST(MorrisViscosity, KinematicViscosityIsDynamicOverDensity) {
  EXPECT_NEAR(k::MorrisViscosity::kinematicViscosity({kEta}, kRho, kH, kC), kEta / kRho, 1e-16 * kEta / kRho);
}

// ======================================================================== artificial viscosity specifics
// Zero (exactly) for receding and tangential pairs (v_ab·r_ab >= 0), non-zero and along r_ab for approaching
// ones
// (|a × r̂| <= 4 ε |a|: a scalar times r_ab). Representative: about half of the random pairs approach.
TEST(ArtificialViscosityLiggghts, ActsOnlyOnApproachingPairsAlongTheirSeparation) {
  const auto p = paperParams<k::ArtificialViscosityLiggghts>();
  int approaching = 0, receding = 0;
  for (const RandomPair& rp : randomPairs(2000, false)) {
    const Vec a = k::ArtificialViscosityLiggghts::acceleration(p, rp.ab);
    if (rp.ab.vab.dot(rp.ab.rab) >= 0) {
      ++receding;
      EXPECT_EQ(a.norm(), 0.0);
    } else {
      ++approaching;
      EXPECT_GT(a.norm(), 0.0);
      EXPECT_LE(a.cross(rp.ab.rab.normalized()).norm(), 4 * kEps * a.norm());
    }
  }
  EXPECT_GE(approaching, 600);
  EXPECT_GE(receding, 600);
  // Tangential motion (v_ab ⊥ r_ab): v·r = 0 exactly, no force.
  Pair tangential = makePair(kMass, kRho, kRho, Vec(1e-6, 0, 0), Vec(0, 0.4, -0.2));
  EXPECT_EQ(k::ArtificialViscosityLiggghts::acceleration(p, tangential).norm(), 0.0);
}

// By hand, round numbers: m_b = 1, ρ_a = 2, ρ_b = 4, c = 2, h = 10, r_ab = (3, 4, 0), v_ab = (−1, −1, 0)
// (v·r = −7), dW/dr = −0.2, η_art = 1 (explicit, and the default 0.01 h² = 1):
//   μ = 10·(−7)/(25 + 1) = −35/13;  Π = (−α c μ + β μ²)·2/6;
//   a = −m_b Π (dW/dr)/r r_ab = 0.04 Π (3, 4, 0).
//   α = 1, β = 0: Π = 70/39 → a = (8.4, 11.2, 0)/39;   α = 1, β = 1: Π = 2135/507 → a = 0.04·2135/507 (3, 4,
//   0).
// Tolerance 1e-15 relative (a few roundings).
TEST(ArtificialViscosityLiggghts, MatchesHandEvaluatedPair) {
  const Pair pair{1.0, 2.0, 4.0, Vec(3, 4, 0), Vec(-1, -1, 0), 5.0, -0.2, 10.0, 2.0};
  const Vec linear = Vec(8.4, 11.2, 0) / 39.0;
  const Vec quadratic = 0.04 * 2135.0 / 507.0 * Vec(3, 4, 0);
  for (double etaArt : {1.0, -1.0}) {
    const Vec a0 = k::ArtificialViscosityLiggghts::acceleration({1.0, 0.0, etaArt}, pair);
    const Vec a1 = k::ArtificialViscosityLiggghts::acceleration({1.0, 1.0, etaArt}, pair);
    EXPECT_LE((a0 - linear).norm(), 1e-15 * linear.norm()) << "η_art = " << etaArt;
    EXPECT_LE((a1 - quadratic).norm(), 1e-15 * quadratic.norm()) << "η_art = " << etaArt;
  }
}

// ν = α h c/20 (the header's 3D continuum value; its physics is checked by the quadrature test above),
// here for several α, h, c: closed form to 1e-15 relative.
TEST(ArtificialViscosityLiggghts, KinematicViscosityIsAlphaHCOverTwenty) {
  for (double alpha : {0.1, 1.0, 2.5})
    for (double h : {1.5e-6, 3e-3})
      for (double c : {94.07, 10.0}) {
        const double expected = alpha * h * c / 20.0;
        EXPECT_NEAR(k::ArtificialViscosityLiggghts::kinematicViscosity({alpha, 0.0, -1.0}, kRho, h, c),
                    expected, 1e-15 * expected);
      }
}

}  // namespace
}  // namespace demsph::verification
