// Property suite of the smoothing kernels (kernels/smoothing/*.hpp; Nassauer, Liedke & Kuna 2016, Eqs. 7–11,
// doi 10.1007/s40571-015-0097-9): every member of kernels::SmoothingKernels passes the same checks.
//   * ∫W dV = 1 in 1D, 2D and 3D: radial Gauss–Kronrod quadrature, piece by piece between the knots;
//   * σ_D and f(0) against the exact constants (exact integration of the polynomial pieces, derived below);
//   * compact support: f = f' = 0 at and beyond the support, f → 0 continuously;
//   * W >= 0 and non-increasing (f' <= 0), f'(0) = 0;
//   * dfdq against f: the integration-by-parts identity ∫ q f' dV = −D ∫ f dV and central finite differences;
//   * f ∈ C² at every knot (the three kernels are C² or smoother);
//   * the dimensional kernelW / kernelDWdr: ∫W(r, h) dV = 1 for any h, dW/dr = finite difference of W;
//   * float evaluations agree with the (verified) double ones to a few float roundings.
#include <gtest/gtest.h>

#include <array>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/mp11.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "kernels/registry.hpp"
#include "kernels/smoothing/kernel.hpp"
#include "sph/kernel_reference.hpp"

namespace demsph::verification {
namespace {

namespace k = demsph::kernels;
namespace mp = boost::mp11;
using std::numbers::pi;

double surfaceMeasure(int dim) {
  return dim == 1 ? 2.0 : dim == 2 ? 2.0 * pi : 4.0 * pi;
}

/// ∫_0^support g(q) dq, one Gauss–Kronrod (61 points, adaptive) per polynomial piece: exact to round-off for
/// the piecewise polynomials of degree <= 8 integrated here.
template <class K, class G>
double integrateOverSupport(G g) {
  static_assert(KernelReference<K>::knots.back() == K::support, "the last knot is the support");
  double a = 0.0, total = 0.0;
  for (double b : KernelReference<K>::knots) {
    total += boost::math::quadrature::gauss_kronrod<double, 61>::integrate(g, a, b, 10, 1e-15);
    a = b;
  }
  return total;
}

/// max |f| over the support (f(0) for these bell shapes; sampled so a non-monotone f would count too).
template <class K>
double maxAbsF(int dim) {
  double m = 0.0;
  for (int i = 0; i <= 4000; ++i)
    m = std::max(m, std::abs(K::template f<double>(K::support * i / 4000.0, dim)));
  return m;
}

// gtest names from the registry names ("cubic_spline", "cubic_spline_float").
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

// ================================================================ shape analytics in double, every kernel
template <class K>
class KernelShape : public ::testing::Test {};
using KernelTypes = mp::mp_rename<k::SmoothingKernels, ::testing::Types>;
TYPED_TEST_SUITE(KernelShape, KernelTypes, RegistryNames);

// ∫ W dV = σ_D ∫ S_D q^(D−1) f(q) dq = 1. Tolerance 1e-12: the quadrature is exact for these polynomial
// pieces, what is left is round-off (~1e-15 × the O(10²) terms of the quintic); a wrong constant is off by >=
// 1e-3.
TYPED_TEST(KernelShape, IntegratesToOneInOneTwoAndThreeDimensions) {
  using K = TypeParam;
  for (int dim = 1; dim <= 3; ++dim) {
    const double integral = integrateOverSupport<K>([dim](double q) {
      return surfaceMeasure(dim) * std::pow(q, dim - 1) * K::template f<double>(q, dim);
    });
    const double normalised = K::template sigma<double>(dim) * integral;
    EXPECT_NEAR(normalised, 1.0, 1e-12) << "dim " << dim << ": σ_D ∫ f dV = " << normalised;
  }
}

// σ_D and f(0) against the exact constants above (relative 1e-15: both are a few correctly rounded
// operations).
TYPED_TEST(KernelShape, SigmaAndCentralValueMatchExactConstants) {
  using K = TypeParam;
  using Ref = KernelReference<K>;
  for (int dim = 1; dim <= 3; ++dim) {
    const double expected = Ref::sigma[dim - 1];
    EXPECT_NEAR(K::template sigma<double>(dim), expected, 1e-15 * expected) << "σ_" << dim;
    EXPECT_NEAR(K::template f<double>(0.0, dim), Ref::f0, 1e-15 * Ref::f0) << "f(0), dim " << dim;
  }
}

// Compact support: f and f' are exactly zero at and beyond the support (a branch, no rounding), and f tends
// to zero continuously from inside: by the mean value theorem |f(s − δ)| <= δ max|f'|; with f ∈ C² it is
// O(δ³), so the bound δ² max|f| (δ = 1e-4) holds for a C² kernel and fails for one that jumps or kinks at the
// support.
TYPED_TEST(KernelShape, VanishesWithItsSlopeAtAndBeyondSupport) {
  using K = TypeParam;
  const double s = K::support;
  for (int dim = 1; dim <= 3; ++dim) {
    for (double q : {s, std::nextafter(s, 2 * s), s * (1 + 1e-12), s + 1e-6, s + 0.5, 2 * s, 1e3, 1e300}) {
      EXPECT_EQ(K::template f<double>(q, dim), 0.0) << "q = " << q << ", dim " << dim;
      EXPECT_EQ(K::template dfdq<double>(q, dim), 0.0) << "q = " << q << ", dim " << dim;
    }
    const double m0 = maxAbsF<K>(dim);
    const double delta = 1e-4;
    EXPECT_LE(std::abs(K::template f<double>(s - delta, dim)), delta * delta * m0) << "dim " << dim;
    EXPECT_LE(std::abs(K::template dfdq<double>(s - delta, dim)), delta * m0) << "dim " << dim;
  }
}

// W >= 0 everywhere and non-increasing in q (f' <= 0): a bell-shaped weight, so the pressure term is
// repulsive. f'(0) = 0 (|f'(0)| <= 1e-14 f(0): the cancelling terms of the quintic are O(400)): ∇W is
// continuous at r = 0.
TYPED_TEST(KernelShape, IsNonNegativeNonIncreasingAndFlatAtOrigin) {
  using K = TypeParam;
  for (int dim = 1; dim <= 3; ++dim) {
    int negative = 0, rising = 0;
    double previous = K::template f<double>(0.0, dim);
    for (int i = 0; i <= 20000; ++i) {
      const double q = 1.25 * K::support * i / 20000.0;
      const double f = K::template f<double>(q, dim);
      if (f < 0.0) ++negative;
      if (K::template dfdq<double>(q, dim) > 0.0 || f > previous) ++rising;
      previous = f;
    }
    EXPECT_EQ(negative, 0) << "dim " << dim;
    EXPECT_EQ(rising, 0) << "dim " << dim;
    EXPECT_NEAR(K::template dfdq<double>(0.0, dim), 0.0, 1e-14 * KernelReference<K>::f0) << "dim " << dim;
  }
}

// Integration by parts: ∫ q f'(q) S_D q^(D−1) dq = −D ∫ f S_D q^(D−1) dq (the radial form of ∫ r·∇W dV = −D;
// ∫∇W dV itself is zero by symmetry and tests nothing). The ratio does not involve σ, so it checks dfdq
// against f alone. Tolerance 1e-12: exact quadrature, round-off only; an f' off by a factor or a term fails
// by O(1).
TYPED_TEST(KernelShape, SlopeSatisfiesIntegrationByPartsIdentity) {
  using K = TypeParam;
  for (int dim = 1; dim <= 3; ++dim) {
    const double moment = integrateOverSupport<K>([dim](double q) {
      return surfaceMeasure(dim) * std::pow(q, dim) * K::template dfdq<double>(q, dim);
    });
    const double mass = integrateOverSupport<K>([dim](double q) {
      return surfaceMeasure(dim) * std::pow(q, dim - 1) * K::template f<double>(q, dim);
    });
    EXPECT_NEAR(moment / mass, -double(dim), 1e-12 * dim) << "dim " << dim;
  }
}

// dfdq against the central difference (f(q+δ) − f(q−δ))/2δ at 5000 points in (0, 1.25 support], δ = 1e-5.
// Error bound: truncation δ²/6 max|f'''| (f ∈ C², f''' piecewise bounded: 4.5 cubic, 216 quintic, 15 Wendland
// (15 t² − 7.5 q t at q = 0), i.e. <= 15 max|f|) plus rounding ~ 2ε max|f|/(2δ) ~ 1e-11 max|f|: together
// <= 2.6e-10 max|f|. Tolerance 1e-8 max|f| leaves a 40× margin and catches any slope error above 1e-8 of the
// kernel's scale.
TYPED_TEST(KernelShape, SlopeMatchesCentralFiniteDifference) {
  using K = TypeParam;
  const double delta = 1e-5;
  for (int dim = 1; dim <= 3; ++dim) {
    const double tol = 1e-8 * maxAbsF<K>(dim);
    double worst = 0.0, worstQ = 0.0;
    for (int i = 1; i <= 5000; ++i) {
      const double q = 1.25 * K::support * i / 5000.0;
      const double fd =
          (K::template f<double>(q + delta, dim) - K::template f<double>(q - delta, dim)) / (2 * delta);
      const double err = std::abs(K::template dfdq<double>(q, dim) - fd);
      if (err > worst) worst = err, worstQ = q;
    }
    EXPECT_LE(worst, tol) << "dim " << dim << ", worst at q = " << worstQ;
  }
}

// f, f' and f'' continuous at every knot (the three kernels are C² or smoother). With δ = 1e-9 a continuous f
// changes across the knot by <= 2δ max|f'| ~ 2e-9 max|f| and f' by <= 2δ max|f''| (max|f''| <= 5 max|f|, the
// Wendland's f''(0) = −5), so 1e-7 max|f| bounds both. f'' from one-sided differences of f' with δ₂ = 1e-6:
// the two sides differ by <= δ₂ max|f'''| + 4ε max|f'|/δ₂ <= 1.5e-5 max|f|; tolerance 1e-4 max|f|. A jump in
// f'' (a C¹ kernel) is O(max|f|).
TYPED_TEST(KernelShape, IsTwiceContinuouslyDifferentiableAtKnots) {
  using K = TypeParam;
  for (int dim = 1; dim <= 3; ++dim) {
    const double m0 = maxAbsF<K>(dim);
    for (double knot : KernelReference<K>::knots) {
      const double d1 = 1e-9;
      const double jumpF = K::template f<double>(knot + d1, dim) - K::template f<double>(knot - d1, dim);
      const double jumpDf =
          K::template dfdq<double>(knot + d1, dim) - K::template dfdq<double>(knot - d1, dim);
      EXPECT_LE(std::abs(jumpF), 1e-7 * m0) << "f at knot " << knot << ", dim " << dim;
      EXPECT_LE(std::abs(jumpDf), 1e-7 * m0) << "f' at knot " << knot << ", dim " << dim;
      const double d2 = 1e-6;
      const double df0 = K::template dfdq<double>(knot, dim);
      const double right = (K::template dfdq<double>(knot + d2, dim) - df0) / d2;
      const double left = (df0 - K::template dfdq<double>(knot - d2, dim)) / d2;
      EXPECT_LE(std::abs(right - left), 1e-4 * m0) << "f'' at knot " << knot << ", dim " << dim;
    }
  }
}

// The dimensional kernel: ∫ W(r, h) S_D r^(D−1) dr = 1 for any h (the 1/h^D scaling), and kernelDWdr equals
// the central difference of kernelW in r (step 1e-5 h; same error budget as above, scaled by σ/h^(D+1)).
TYPED_TEST(KernelShape, DimensionalKernelIsNormalisedForAnySmoothingLength) {
  using K = TypeParam;
  for (double h : {1.5e-6, 0.37, 3.0}) {
    for (int dim = 1; dim <= 3; ++dim) {
      double a = 0.0, total = 0.0;
      for (double b : KernelReference<K>::knots) {
        total += boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
            [&](double r) { return surfaceMeasure(dim) * std::pow(r, dim - 1) * k::kernelW<K>(r, h, dim); },
            a * h, b * h, 10, 1e-15);
        a = b;
      }
      EXPECT_NEAR(total, 1.0, 1e-12) << "h = " << h << ", dim " << dim;
      const double scale = K::template sigma<double>(dim) * maxAbsF<K>(dim) / std::pow(h, dim + 1);
      double worst = 0.0;
      for (int i = 1; i <= 500; ++i) {
        const double r = 1.2 * K::support * h * i / 500.0, dr = 1e-5 * h;
        const double fd = (k::kernelW<K>(r + dr, h, dim) - k::kernelW<K>(r - dr, h, dim)) / (2 * dr);
        worst = std::max(worst, std::abs(k::kernelDWdr<K>(r, h, dim) - fd));
      }
      EXPECT_LE(worst, 1e-8 * scale) << "h = " << h << ", dim " << dim;
    }
  }
}

// ================================================================================ float evaluations
template <class K>
class KernelInFloat : public ::testing::Test {};
TYPED_TEST_SUITE(KernelInFloat, KernelTypes, RegistryNames);

// f<float> and dfdq<float> against the double evaluation at the same q (the double kernel is verified above).
// Bound: each evaluation is a handful of roundings of terms up to 6 max|f| (the quintic's 5·3⁴ = 405 against
// f(0) = 66), i.e. <= ~20 ε_f max|f|; tolerance 32 ε_f max|f| (ε_f = 1.19e-7).
TYPED_TEST(KernelInFloat, AgreesWithDoubleToFloatRounding) {
  using K = TypeParam;
  const double epsF = std::numeric_limits<float>::epsilon();
  for (int dim = 1; dim <= 3; ++dim) {
    const double m0 = maxAbsF<K>(dim);
    double worstF = 0.0, worstDf = 0.0;
    for (int i = 0; i <= 20000; ++i) {
      const float q = float(1.25 * K::support * i / 20000.0);
      worstF =
          std::max(worstF, std::abs(double(K::template f<float>(q, dim)) - K::template f<double>(q, dim)));
      worstDf = std::max(
          worstDf, std::abs(double(K::template dfdq<float>(q, dim)) - K::template dfdq<double>(q, dim)));
    }
    EXPECT_LE(worstF, 32 * epsF * m0) << "dim " << dim;
    EXPECT_LE(worstDf, 32 * epsF * m0) << "dim " << dim;
    // σ_D in float is σ_D in double rounded (a division or two: 2 ε_f); its value is checked in double above.
    const double sigmaD = K::template sigma<double>(dim);
    EXPECT_NEAR(double(K::template sigma<float>(dim)), sigmaD, 2 * epsF * sigmaD)
        << "σ_" << dim << " in float";
  }
}

// The float kernel integrates to one (quadrature in double of the float f): the float evaluation error above,
// <= 32 ε_f max|f| pointwise, averages to well below 32 ε_f relative; tolerance 32 ε_f = 3.8e-6.
TYPED_TEST(KernelInFloat, IntegratesToOneInOneTwoAndThreeDimensions) {
  using K = TypeParam;
  for (int dim = 1; dim <= 3; ++dim) {
    const double integral = integrateOverSupport<K>([dim](double q) {
      return surfaceMeasure(dim) * std::pow(q, dim - 1) * double(K::template f<float>(float(q), dim));
    });
    const double normalised = double(K::template sigma<float>(dim)) * integral;
    EXPECT_NEAR(normalised, 1.0, 32 * std::numeric_limits<float>::epsilon()) << "dim " << dim;
  }
}

// Compact support and positivity hold exactly in float too.
TYPED_TEST(KernelInFloat, VanishesBeyondSupportAndIsNonNegative) {
  using K = TypeParam;
  const float s = float(K::support);
  for (int dim = 1; dim <= 3; ++dim) {
    for (float q : {s, std::nextafter(s, 2 * s), s + 0.5f, 1e30f}) {
      EXPECT_EQ(K::template f<float>(q, dim), 0.0f) << "q = " << q;
      EXPECT_EQ(K::template dfdq<float>(q, dim), 0.0f) << "q = " << q;
    }
    int negative = 0;
    for (int i = 0; i <= 20000; ++i)
      if (K::template f<float>(float(1.25 * K::support * i / 20000.0), dim) < 0.0f) ++negative;
    EXPECT_EQ(negative, 0) << "dim " << dim;
  }
}

}  // namespace
}  // namespace demsph::verification
