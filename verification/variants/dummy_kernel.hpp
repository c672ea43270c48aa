// A test-only smoothing kernel: the cubic spline stretched by s = 1.25, W_dummy(r, h) = W_cubic(r, 1.25 h)
// (support 2.5 h; f(q) = f_cubic(q/s), σ_D = σ_D,cubic / s^D). It exists to prove that a variant is one
// header plus one registry line: with the CMake option DEMSPH_TEST_DUMMY_VARIANT (OFF by default)
// kernels/registry.hpp appends it to SmoothingKernels, and it is instantiated
// (reference/run/*_instantiate.hpp), property-tested (the typed suites over SmoothingKernels) and benchmarked
// (benchmarks/sph_bench.cpp) with no other edit (docs/adding-a-variant.md). Its reference value comes free:
// the stretched cubic spline's closed form.
#pragma once

#include <string_view>

#include "kernels/smoothing/cubic_spline.hpp"

namespace demsph::verification {

struct DummyKernel {
  static constexpr std::string_view name = "dummy_kernel";
  static constexpr double kStretch = 1.25;                                     ///< s [-]
  static constexpr double support = kStretch * kernels::CubicSpline::support;  ///< 2.5 [-]
  template <class Real>
  static constexpr Real sigma(int dim) {
    Real s = Real(1);
    for (int i = 0; i < dim; ++i) s *= Real(kStretch);
    return kernels::CubicSpline::sigma<Real>(dim) / s;
  }
  template <class Real>
  static constexpr Real f(Real q, int dim = 3) {
    return kernels::CubicSpline::f<Real>(q / Real(kStretch), dim);
  }
  template <class Real>
  static constexpr Real dfdq(Real q, int dim = 3) {
    return kernels::CubicSpline::dfdq<Real>(q / Real(kStretch), dim) / Real(kStretch);
  }
};

}  // namespace demsph::verification
