// The watchdog run after every step. A fluid state is good when every position, velocity and density is
// finite and every density lies in [0.5 ρ0, 2 ρ0] (a weakly compressible fluid stays within about 1 % of ρ0;
// a factor 2 means the integration has blown up, typically from a step above the stability limit). A DEM
// state is good when every body's position, velocity and angular velocity is finite and no free body is
// faster (|v| + |ω| r) than 100 × the impact speed (energy comes from nowhere when a step misses a contact's
// stiffness: the overlap grows deep in one step and pushes back hard).
#pragma once

#include <cmath>
#include <optional>
#include <span>
#include <sstream>
#include <string>

#include "run/scene.hpp"
#include "sph/fluid_state.hpp"

namespace demsph::run {

inline constexpr double kMinDensityRatio = 0.5;  ///< ρ / ρ0 below this stops the run [-]
inline constexpr double kMaxDensityRatio = 2.0;  ///< ρ / ρ0 above this stops the run [-]
inline constexpr double kMaxSpeedRatio =
    100.0;  ///< a free body faster than this × the impact speed stops a DEM run [-]

namespace detail {
template <class V>
std::string vectorText(const V& v) {
  std::ostringstream out;
  out.precision(9);
  out << '(' << double(v[0]) << ", " << double(v[1]) << ", " << double(v[2]) << ')';
  return out.str();
}
template <class V>
bool finite3(const V& v) {
  return std::isfinite(double(v[0])) && std::isfinite(double(v[1])) && std::isfinite(double(v[2]));
}
}  // namespace detail

/// Nothing if every body is good; otherwise what is wrong with the first bad body (in case order), e.g.
/// "body "ball": speed |v| + |ω| r = 212.3 m/s exceeds 100 × the impact speed 1 m/s". `impactSpeed` [m/s]:
/// 0 means no speed limit.
inline std::optional<std::string> checkBodies(std::span<const dem::DemBody> bodies, double impactSpeed) {
  for (const dem::DemBody& b : bodies) {
    const std::string who = "body \"" + b.name + "\": ";
    if (!detail::finite3(b.body.x))
      return who + "position " + detail::vectorText(b.body.x) + " m is not finite";
    if (!detail::finite3(b.body.v))
      return who + "velocity " + detail::vectorText(b.body.v) + " m/s is not finite";
    const Eigen::Vector3d w = b.body.omega();
    if (!detail::finite3(w))
      return who + "angular velocity " + detail::vectorText(w) + " rad/s is not finite";
    if (b.body.motion != dem::Motion::Free || !(impactSpeed > 0.0)) continue;
    const double speed = surfaceSpeed(b);
    if (speed > kMaxSpeedRatio * impactSpeed) {
      std::ostringstream out;
      out.precision(6);
      out << who << "speed |v| + |ω| r = " << speed << " m/s exceeds " << kMaxSpeedRatio
          << " × the impact speed " << impactSpeed << " m/s (velocity " << detail::vectorText(b.body.v)
          << " m/s, angular velocity " << detail::vectorText(w) << " rad/s)";
      return out.str();
    }
  }
  return std::nullopt;
}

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
