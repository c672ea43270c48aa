// Smoothed, history-free Coulomb friction (Nassauer, Liedke & Kuna 2016, §2: "a smooth algebraic function is
// used for the transition between static and kinetic friction", after their ref. [23], which is not public):
//   F_t = −μ Fn · v_t / sqrt(|v_t|² + v_r²)
// on body A, with v_t the tangential velocity of A relative to B at the contact point and v_r the
// regularisation velocity [m/s]. |F_t| = μ Fn s/sqrt(1 + s²), s = |v_t|/v_r: linear (a viscous stick) for
// |v_t| ≪ v_r, Coulomb's μ Fn for |v_t| ≫ v_r (within 1 % above 7 v_r). The price of having no history: a
// body held by friction creeps. On an incline of angle θ < atan μ the creep speed is exactly
//   v_creep = v_r tan θ / sqrt(μ² − tan² θ).
#pragma once

#include <cmath>
#include <string_view>

#include "kernels/concepts.hpp"
#include "kernels/contact/material.hpp"

namespace demsph::kernels {

struct SmoothedCoulomb {
  static constexpr std::string_view name = "smoothed_coulomb";

  struct Params {
    double mu = 0.0;              ///< μ [-]
    double regularization = 0.0;  ///< v_r [m/s], > 0
  };

  static Params mix(const Material& a, const Material& b, double regularization) {
    return Params{pairMean(a.friction, b.friction), regularization};
  }

  /// Friction force on A [N] for normal force Fn [N] and tangential relative velocity vt [m/s].
  static geometry::Vec3 force(const Params& p, double Fn, const geometry::Vec3& vt) {
    return (-p.mu * Fn / std::sqrt(vt.squaredNorm() + p.regularization * p.regularization)) * vt;
  }
};
static_assert(FrictionLaw<SmoothedCoulomb>);

/// No friction: the null policy; the contact loop skips the tangential part at compile time.
struct NoFriction {
  static constexpr std::string_view name = "none";
  struct Params {};
  static Params mix(const Material&, const Material&, double) { return {}; }
  static geometry::Vec3 force(const Params&, double, const geometry::Vec3&) { return geometry::Vec3::Zero(); }
};
static_assert(FrictionLaw<NoFriction>);

}  // namespace demsph::kernels
