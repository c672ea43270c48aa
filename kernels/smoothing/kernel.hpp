// The dimensional smoothing kernel built from a dimensionless shape type K (cubic_spline.hpp, ...):
//   W(r, h) = σ_D/h^D · f(r/h),   ∇_a W_ab = (r_ab/|r_ab|) · σ_D/h^(D+1) · f'(q)   (paper Eqs. 7–11).
// A free function pair, stateless: h is an argument, nothing is static and mutable.
#pragma once

#include <concepts>
#include <string_view>

namespace demsph::kernels {

/// A smoothing-kernel shape: a name, a support radius in units of h, σ_D, f(q) and df/dq.
template <class K>
concept SmoothingKernel = requires(double q, int dim) {
  { K::name } -> std::convertible_to<std::string_view>;
  { K::support } -> std::convertible_to<double>;
  { K::template sigma<double>(dim) } -> std::same_as<double>;
  { K::template f<double>(q, dim) } -> std::same_as<double>;
  { K::template dfdq<double>(q, dim) } -> std::same_as<double>;
};

template <class Real>
constexpr Real ipow(Real x, int n) {
  Real r = Real(1);
  for (int i = 0; i < n; ++i) r *= x;
  return r;
}

/// W(r, h) [1/m^D].
template <SmoothingKernel K, class Real>
constexpr Real kernelW(Real r, Real h, int dim = 3) {
  return K::template sigma<Real>(dim) / ipow(h, dim) * K::template f<Real>(r / h, dim);
}

/// dW/dr (r, h) [1/m^(D+1)]: ∇_a W_ab = (r_ab/|r_ab|) · dW/dr.
template <SmoothingKernel K, class Real>
constexpr Real kernelDWdr(Real r, Real h, int dim = 3) {
  return K::template sigma<Real>(dim) / ipow(h, dim + 1) * K::template dfdq<Real>(r / h, dim);
}

}  // namespace demsph::kernels
