// Uses the installed demsph headers and libraries as another code would, and checks three numbers against
// independent values (exit 0 when all hold, 1 with a message otherwise):
//  - the volume of a regular icosahedron of circumradius R from demsph::geometry against the closed form
//    V = 5 (3 + √5) a³ / 12 with edge a = 4 R / √(10 + 2√5) (tolerance 1e-13 relative: the divergence-theorem
//    sum over 20 faces rounds at a few ulp);
//  - the cubic spline's 3-D normalisation 4π σ₃ ∫₀² f(q) q² dq = 1 by Boost.Math's Gauss–Legendre rule (exact
//  for
//    the spline's polynomial pieces, so tolerance 1e-14);
//  - the registry (kernels/registry.hpp) naming the paper's kernel "cubic_spline" first.
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "geometry/shapes.hpp"
#include "kernels/registry.hpp"

int main() {
  namespace k = demsph::kernels;
  int failures = 0;
  auto check = [&](bool ok, const char* what, double got, double want) {
    std::printf("%s: %.17g (expected %.17g)%s\n", what, got, want, ok ? "" : "  FAILED");
    failures += ok ? 0 : 1;
  };
  const double r = 3e-6;  // [m]
  const double a = 4.0 * r / std::sqrt(10.0 + 2.0 * std::sqrt(5.0));
  const double exact = 5.0 * (3.0 + std::sqrt(5.0)) * a * a * a / 12.0;
  const double volume = demsph::geometry::shapes::icosahedron(r).volume();
  check(std::abs(volume / exact - 1.0) < 1e-13, "icosahedron volume [m^3]", volume, exact);

  using Gauss = boost::math::quadrature::gauss<double, 10>;
  auto moment = [](double q) { return k::CubicSpline::f(q) * q * q; };
  const double norm = 4.0 * std::numbers::pi * k::CubicSpline::sigma<double>(3) *
                      (Gauss::integrate(moment, 0.0, 1.0) + Gauss::integrate(moment, 1.0, 2.0));
  check(std::abs(norm - 1.0) < 1e-14, "cubic spline normalisation [-]", norm, 1.0);

  const auto names = k::names<k::SmoothingKernels>();
  const bool first = !names.empty() && names.front() == "cubic_spline";
  std::printf("first smoothing kernel: %s%s\n", names.empty() ? "(none)" : std::string(names.front()).c_str(),
              first ? "" : "  FAILED");
  failures += first ? 0 : 1;
  return failures == 0 ? 0 : 1;
}
