// Reference values of the test-only dummy kernel (dummy_kernel.hpp: the cubic spline stretched by s = 1.25),
// for the kernel suites (verification/sph/kernel_reference.hpp includes this under
// DEMSPH_TEST_DUMMY_VARIANT). Each follows from the cubic spline's by the stretch, not from the dummy's code:
// σ_D = σ_D,cubic / s^D, f(0) = 1, the knots 1.25 and 2.5 (s × the cubic's 1 and 2). Lattice: at h/l
// = 1.2, 1.5, 2.0 the dummy is the cubic spline at s h = 1.5, 1.875, 2.5 l, so the cubic's bounds hold;
// neighbours at h = 1.5 l inside its support 2.5 h = 3.75 l: the lattice points with 0 < i² + j² + k² <= 14,
// Σ_{n=1..14} r₃(n) = 92 + 30+24+24+8+24+48 = 250 (OEIS A005875).
#pragma once

#include <array>
#include <numbers>

#include "variants/dummy_kernel.hpp"

namespace demsph::verification {

template <>
struct KernelReference<DummyKernel> {
  static constexpr std::array<double, 3> sigma{2.0 / 3.0 / 1.25, 10.0 / (7.0 * std::numbers::pi) / 1.5625,
                                               1.0 / std::numbers::pi / 1.953125};
  static constexpr double f0 = 1.0;
  static constexpr std::array<double, 2> knots{1.25, 2.5};
};
template <>
struct LatticeReference<DummyKernel> {
  static constexpr double sumBound = 1e-2, momentBound = 3e-2;
  static constexpr int neighboursAt1p5 = 250;
};

}  // namespace demsph::verification
