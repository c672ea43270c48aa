// The watchdog run after every step. A fluid state is good when every position, velocity and density is
// finite and every density lies in [0.7 ρ0, 1.3 ρ0] (a weakly compressible fluid is set up to stay within
// about 1 % of ρ0, Ma² at Ma = 0.1; 30 % is thirty times that, where the model means nothing: either the
// integration is blowing up, typically from a step above the stability limit, or Ma approaches 1). A DEM
// state is good when every body's position, velocity and angular velocity is finite and no free body is
// faster (|v| + |ω| r) than 100 × the impact speed (energy comes from nowhere when a step misses a contact's
// stiffness: the overlap grows deep in one step and pushes back hard), and no free body's surface moved
// further in the step, (|v| + |ω| r) dt with v the half-step velocity that drifted it, than half its bounding
// radius r (kMaxStepTravel): beyond that a step
// can carry a grain through a thin plate or past another grain before any overlap is seen (tunnelling), and
// no later check would notice. The travel rule uses the bounding radius, so it does not see a flat grain
// crossing a plate edge-first faster than its thickness per step.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <ostream>
#include <span>
#include <sstream>
#include <string>

#include "cases/json_reader.hpp"
#include "run/monitors.hpp"
#include "run/scene.hpp"
#include "sph/fluid_state.hpp"

namespace demsph::run {

inline constexpr double kMinDensityRatio = 0.7;  ///< ρ / ρ0 below this stops the run [-]
inline constexpr double kMaxDensityRatio = 1.3;  ///< ρ / ρ0 above this stops the run [-]
inline constexpr double kMaxSpeedRatio =
    100.0;  ///< a free body faster than this × the impact speed stops a DEM run [-]
inline constexpr double kMaxStepTravel = 0.5;  ///< a free body whose surface moved more than this × its
                                               ///< bounding radius in one step stops a run [-]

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
/// 0 means no speed limit. `dt` [s], the step just taken (the bodies' forces those of its closing kick): a
/// free body whose surface moved more than kMaxStepTravel × its bounding radius in it is bad (tunnelling),
/// e.g. "body "grain": its surface moved (|v| + |ω| r) dt = 0.0005 m in one step (|v| = 10 m/s at the half
/// step), more than 0.5 × its bounding radius r = 0.000173205 m: contacts can be missed (tunnelling); lower
/// the step"; 0 means no travel limit.
inline std::optional<std::string> checkBodies(std::span<const dem::DemBody> bodies, double impactSpeed,
                                              double dt = 0.0) {
  for (const dem::DemBody& b : bodies) {
    const std::string who = "body \"" + b.name + "\": ";
    if (!detail::finite3(b.body.x))
      return who + "position " + detail::vectorText(b.body.x) + " m is not finite";
    if (!detail::finite3(b.body.v))
      return who + "velocity " + detail::vectorText(b.body.v) + " m/s is not finite";
    const Eigen::Vector3d w = b.body.omega();
    if (!detail::finite3(w))
      return who + "angular velocity " + detail::vectorText(w) + " rad/s is not finite";
    if (b.body.motion != dem::Motion::Free) continue;
    const double speed = surfaceSpeed(b);
    if (impactSpeed > 0.0 && speed > kMaxSpeedRatio * impactSpeed) {
      std::ostringstream out;
      out.precision(6);
      out << who << "speed |v| + |ω| r = " << speed << " m/s exceeds " << kMaxSpeedRatio
          << " × the impact speed " << impactSpeed << " m/s (velocity " << detail::vectorText(b.body.v)
          << " m/s, angular velocity " << detail::vectorText(w) << " rad/s)";
      return out.str();
    }
    // The step's drift used the half-step velocity: v − ½ dt F/m with the force of the closing kick.
    const Eigen::Vector3d vHalf = b.body.v - (0.5 * dt / b.body.mass) * b.body.force;
    const double travel = (vHalf.norm() + w.norm() * b.radius()) * dt;
    if (dt > 0.0 && travel > kMaxStepTravel * b.radius()) {
      std::ostringstream out;
      out.precision(6);
      out << who << "its surface moved (|v| + |ω| r) dt = " << travel
          << " m in one step (|v| = " << vHalf.norm() << " m/s at the half step), more than "
          << kMaxStepTravel << " × its bounding radius r = " << b.radius()
          << " m: contacts can be missed (tunnelling); lower the step";
      return out.str();
    }
  }
  return std::nullopt;
}

/// A contact deeper than this × the smaller body's bounding radius gets a warning, once per run [-]. The laws
/// are small-strain models (Hertz: d ≪ R); at 0.1 R they describe the model, not a solid, and above the
/// escape depth a sphere passes through another one without a diagnostic (docs/stability.md).
inline constexpr double kDeepOverlapWarning = 0.1;

/// The one warning on `log` of a run the first time a contact is deeper than kDeepOverlapWarning × the
/// smaller bounding radius.
class DeepOverlapWatch {
 public:
  explicit DeepOverlapWatch(std::ostream& log) : log_(log) {}
  void check(std::span<const dem::Contact> contacts, std::span<const dem::DemBody> bodies, double t,
             std::uint64_t step) {
    if (warned_) return;
    for (const dem::Contact& c : contacts) {
      const double r = std::min(bodies[c.a].radius(), bodies[c.b].radius());
      const double ratio = c.depth / r;
      if (!(ratio > kDeepOverlapWarning)) continue;
      warned_ = true;
      std::ostringstream w;
      w.precision(4);
      w << "demsph: warning: bodies \"" << bodies[c.a].name << "\" and \"" << bodies[c.b].name
        << "\" overlap by d = " << c.depth << " m = " << ratio << " × the smaller bounding radius " << r
        << " m at t = " << t << " s (step " << step << "), above " << kDeepOverlapWarning
        << ": the contact laws assume small overlaps (check the initial positions, the stiffness, the impact "
           "speed; a bounding_sphere detector sees a flat body as its bounding sphere)\n";
      log_ << w.str() << std::flush;
      return;
    }
  }

 private:
  std::ostream& log_;
  bool warned_ = false;
};

/// Nothing if the state is good; otherwise what is wrong with the first bad particle (lowest index), e.g.
/// "particle 17: density 1505.2 kg/m^3 is outside [791, 1469] kg/m^3 (0.7 rho0 .. 1.3 rho0)".
template <class Real>
std::optional<std::string> checkState(const sph::FluidState<Real>& s, double rho0) {
  const double lo = kMinDensityRatio * rho0, hi = kMaxDensityRatio * rho0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& x = s.x[i];
    const auto& v = s.v[i];
    const double rho = double(s.rho[i]);
    if (detail::finite3(x) && detail::finite3(v) && rho >= lo && rho <= hi) continue;  // the common case
    const std::string who = "particle " + std::to_string(i) + ": ";
    if (!detail::finite3(x)) return who + "position " + detail::vectorText(x) + " m is not finite";
    if (!detail::finite3(v)) return who + "velocity " + detail::vectorText(v) + " m/s is not finite";
    if (!std::isfinite(rho)) return who + "density " + std::to_string(rho) + " is not finite";
    std::ostringstream out;
    out.precision(9);
    out << who << "density " << rho << " kg/m^3 is outside [" << lo << ", " << hi << "] kg/m^3 ("
        << kMinDensityRatio << " rho0 .. " << kMaxDensityRatio << " rho0)";
    return out.str();
  }
  return std::nullopt;
}

/// At t = 0: refuse (cases::CaseError at the monitor's JSON path) a case whose first sample of `monitors` is
/// not finite: its state overflows a double before the first step (a density of 1e308 kg/m³, ...).
inline void refuseNonFiniteStart(const MonitorSeries& monitors, const std::string& caseFile) {
  if (const auto bad = monitors.lastNonFinite()) {
    throw cases::CaseError(caseFile + ": " + bad->path + ": at t = 0 " + bad->what +
                           ": the case's state overflows a double (its masses, speeds or sizes)");
  }
}

/// After a step: nothing if the last sample of `monitors` is finite; else why not, the sample dropped (the
/// run stops as unstable with the series and the means of the good samples; a value of a monitor overflowing
/// a double is what the writers would refuse).
inline std::optional<std::string> nonFiniteSample(MonitorSeries& monitors) {
  const auto bad = monitors.lastNonFinite();
  if (!bad) return std::nullopt;
  monitors.dropLast();
  return bad->what + " (the state overflows a double)";
}

}  // namespace demsph::run
