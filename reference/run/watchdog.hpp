// The watchdog run after every step: a state is good when every position, velocity and density is finite
// and every density lies in [0.5 ρ0, 2 ρ0] (a weakly compressible fluid stays within about 1 % of ρ0; a
// factor 2 means the integration has blown up, typically from a step above the stability limit).
#pragma once

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "sph/fluid_state.hpp"

namespace demsph::run {

inline constexpr double kMinDensityRatio = 0.5;  ///< ρ / ρ0 below this stops the run [-]
inline constexpr double kMaxDensityRatio = 2.0;  ///< ρ / ρ0 above this stops the run [-]

/// Nothing if the state is good; otherwise what is wrong with the first bad particle (lowest index), e.g.
/// "particle 17: density 2405.2 kg/m^3 is outside [565, 2260] kg/m^3 (0.5 rho0 .. 2 rho0)".
template <class Real>
std::optional<std::string> checkState(const sph::FluidState<Real>& s, double rho0) {
  const double lo = kMinDensityRatio * rho0, hi = kMaxDensityRatio * rho0;
  auto vector = [](const auto& v) {
    std::ostringstream out;
    out.precision(9);
    out << '(' << double(v[0]) << ", " << double(v[1]) << ", " << double(v[2]) << ')';
    return out.str();
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& x = s.x[i];
    const auto& v = s.v[i];
    const double rho = double(s.rho[i]);
    const std::string who = "particle " + std::to_string(i) + ": ";
    if (!(std::isfinite(double(x[0])) && std::isfinite(double(x[1])) && std::isfinite(double(x[2])))) {
      return who + "position " + vector(x) + " m is not finite";
    }
    if (!(std::isfinite(double(v[0])) && std::isfinite(double(v[1])) && std::isfinite(double(v[2])))) {
      return who + "velocity " + vector(v) + " m/s is not finite";
    }
    if (!std::isfinite(rho)) return who + "density " + std::to_string(rho) + " is not finite";
    if (!(rho >= lo && rho <= hi)) {
      std::ostringstream out;
      out.precision(9);
      out << who << "density " << rho << " kg/m^3 is outside [" << lo << ", " << hi
          << "] kg/m^3 (0.5 rho0 .. 2 rho0)";
      return out.str();
    }
  }
  return std::nullopt;
}

}  // namespace demsph::run
