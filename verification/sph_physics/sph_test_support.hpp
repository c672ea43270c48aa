// GoogleTest glue for the SPH physics tests: the typed-test cases built from the registries
// (kernels/registry.hpp), with readable names (cubic_spline_double, ...).
#pragma once

#include <gtest/gtest.h>

#include <boost/mp11.hpp>
#include <cstdio>
#include <string>

#include "kernels/registry.hpp"
#include "slow_mode.hpp"

namespace demsph::verification {

namespace mp = boost::mp11;

/// One typed-test case: a smoothing kernel and a scalar type.
template <class K, class R>
struct KernelScalar {
  using Kernel = K;
  using Real = R;
};

/// Every kernel × scalar of the registries, as ::testing::Types.
using KernelScalarCases =
    mp::mp_rename<mp::mp_product<KernelScalar, kernels::SmoothingKernels, kernels::Scalars>,
                  ::testing::Types>;
/// Every kernel in double.
using KernelDoubleCases =
    mp::mp_rename<mp::mp_product<KernelScalar, kernels::SmoothingKernels, mp::mp_list<double>>,
                  ::testing::Types>;

/// A number for RecordProperty, in scientific notation (std::to_string prints 6 decimals).
inline std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4e", x);
  return buf;
}

/// The default tests leave the quintic spline (support 3h: 3.5 × the pairs, 2.7 × the particles of the
/// smallest periodic box) to the `slow` ones (suites *Slow, verification/slow_mode.hpp, over
/// KernelScalarCases or KernelDoubleCases) where a test does not need every kernel. The cubic spline and
/// Wendland C2 in both scalar types (slow: KernelScalarCases).
using DefaultKernelScalarCases =
    ::testing::Types<KernelScalar<kernels::CubicSpline, double>, KernelScalar<kernels::CubicSpline, float>,
                     KernelScalar<kernels::WendlandC2, double>, KernelScalar<kernels::WendlandC2, float>>;
/// Every kernel in double and the cubic spline and Wendland C2 in float (slow: KernelScalarCases).
using KernelDoubleCubicFloatCases =
    ::testing::Types<KernelScalar<kernels::CubicSpline, double>, KernelScalar<kernels::CubicSpline, float>,
                     KernelScalar<kernels::QuinticSpline, double>, KernelScalar<kernels::WendlandC2, double>,
                     KernelScalar<kernels::WendlandC2, float>>;
/// The cubic spline in double (slow: KernelDoubleCases, every kernel in double).
using DefaultCubicSlowAllCases = ::testing::Types<KernelScalar<kernels::CubicSpline, double>>;

struct KernelScalarNames {
  template <class T>
  static std::string GetName(int) {
    return std::string(kernels::nameOf<typename T::Kernel>()) + "_" +
           std::string(kernels::nameOf<typename T::Real>());
  }
};

}  // namespace demsph::verification
