// Reference values of each smoothing kernel for the typed suites over kernels::SmoothingKernels
// (kernel_properties_test.cpp, kernel_lattice_test.cpp): a new kernel adds its two specialisations here, its
// "reference values" step of docs/adding-a-variant.md. The test-only kernel of DEMSPH_TEST_DUMMY_VARIANT
// brings its own (verification/variants/dummy_kernel_reference.hpp).
#pragma once

#include <array>
#include <numbers>

#include "kernels/registry.hpp"

namespace demsph::verification {

// ------------------------------------------------------------------------------------ reference constants
// Test-side reference data per kernel. σ_D is the exact normalisation 1/∫ S_D q^(D−1) f dq (S_1 = 2, S_2 =
// 2π, S_3 = 4π), worked out by exact integration of the polynomial pieces (Beta integrals ∫_0^a q^n (a−q)^m
// dq = a^(n+m+1) n! m!/(n+m+1)!), independently of the headers:
//   cubic   ∫_0^2 f = 3/4, ∫ q f = 7/20, ∫ q² f = 1/4          → σ = 2/3, 10/(7π), 1/π
//   quintic ∫_0^3 f = 60, ∫ q f = 239/7, ∫ q² f = 30            → σ = 1/120, 7/(478π), 1/(120π)
//   wendland (x = q/2) 1D: 2·2∫(1−x)³(3x+1)dx = 8/5; 2D: 2π·4(4/105 + 1/30) = 4π/7; 3D: 4π·8(1/70 + 1/105) =
//   16π/21
//                                                                → σ = 5/8, 7/(4π), 21/(16π)
// The quintic 3D value differs from the 3/(359π) quoted in kernels/smoothing/quintic_spline.hpp (and widely
// in the literature): 120π·3/(359π) = 360/359, the quoted constant over-normalises by 0.28 %.
template <class K>
struct KernelReference;

template <>
struct KernelReference<kernels::CubicSpline> {
  static constexpr std::array<double, 3> sigma{2.0 / 3.0, 10.0 / (7.0 * std::numbers::pi),
                                               1.0 / std::numbers::pi};
  static constexpr double f0 = 1.0;                        // f(0) = 1 (Eq. 8)
  static constexpr std::array<double, 2> knots{1.0, 2.0};  // piece boundaries, the last one the support
};
template <>
struct KernelReference<kernels::QuinticSpline> {
  static constexpr std::array<double, 3> sigma{1.0 / 120.0, 7.0 / (478.0 * std::numbers::pi),
                                               1.0 / (120.0 * std::numbers::pi)};
  static constexpr double f0 = 66.0;  // 3⁵ − 6·2⁵ + 15 (Morris et al. 1997, Eq. 14)
  static constexpr std::array<double, 3> knots{1.0, 2.0, 3.0};
};
template <>
struct KernelReference<kernels::WendlandC2> {
  static constexpr std::array<double, 3> sigma{5.0 / 8.0, 7.0 / (4.0 * std::numbers::pi),
                                               21.0 / (16.0 * std::numbers::pi)};
  static constexpr double f0 = 1.0;  // (1 − 0)⁴(0 + 1)
  static constexpr std::array<double, 1> knots{2.0};
};

template <class K>
struct LatticeReference;
// Measured |l^D Σ W − 1| (1D/2D/3D, h/l = 1.2/1.5/2.0; see the report table): cubic <= 4.1e-3 (1D at 1.5 l),
// bound 1e-2 (the literature range); quintic <= 2e-4 with the exact σ, bound 1e-3 (the C⁴ quintic aliases
// ~10× less than the cubic); Wendland C2 <= 1.8e-2 (2D/3D at 1.2 l: it is known to need h >~ 1.5 l), bound
// 4e-2. Measured |M − I| of the gradient consistency matrix (3D): cubic <= 1.8e-2 (h = 1.2 l), quintic
// <= 9.3e-4, Wendland <= 1.5e-2; bounds 3e-2, 2e-3, 3e-2. Neighbours inside the support at h = 1.5 l: lattice
// points with 0 < i² + j² + k² < (support·1.5)²:
//   support 2h = 3 l:   Σ_{n=1..8}  r₃(n) = 6+12+8+6+24+24+0+12 = 92   (r₃ = OEIS A005875)
//   support 3h = 4.5 l: Σ_{n=1..20} r₃(n) = 92 + 30+24+24+8+24+48+0+6+48+36+24+24 = 388
template <>
struct LatticeReference<kernels::CubicSpline> {
  static constexpr double sumBound = 1e-2, momentBound = 3e-2;
  static constexpr int neighboursAt1p5 = 92;
};
template <>
struct LatticeReference<kernels::QuinticSpline> {
  static constexpr double sumBound = 1e-3, momentBound = 2e-3;
  static constexpr int neighboursAt1p5 = 388;
};
template <>
struct LatticeReference<kernels::WendlandC2> {
  static constexpr double sumBound = 4e-2, momentBound = 3e-2;
  static constexpr int neighboursAt1p5 = 92;
};

}  // namespace demsph::verification

#ifdef DEMSPH_TEST_DUMMY_VARIANT
#include "variants/dummy_kernel_reference.hpp"
#endif
