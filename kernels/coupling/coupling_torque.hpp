// The viscous torque a wall coupling's reactions miss on a rotating body (ours; not in Nassauer, Liedke &
// Kuna 2016). docs/coupling.md, "The torque on a rotating body".
//
// Both wall couplings (virtual_particle.hpp) hand the body the reaction of a Morris-type viscous term: a
// force along the particle's velocity relative to the surface point. Summed over the particles, that is the
// traction η (∇u)·n of the velocity's normal gradient. The Newtonian traction is η (∇u + ∇uᵀ)·n. Inside the
// fluid the difference does not matter for the momentum (∇·(∇uᵀ) = ∇(∇·u) = 0); at a no-slip wall it is
// fixed by the wall's rigid motion alone: tangential derivatives of u along the wall are those of
// v + ω × r, and ∂u_n/∂n = 0 by continuity, so η (∇u)ᵀ·n = η n × ω, whatever the flow. Over the closed
// surface of a body it exerts no force (∮ n dA × ω = 0) and the torque
//     ∮ r × η (n × ω) dA = η ∮ [n (r·ω) − ω (r·n)] dA = η (V ω − 3 V ω) = −2 η V ω,
// about the centroid (divergence theorem; V the body's volume). For a sphere rotating at Ω in fluid at rest,
// the Morris traction gives 2/3 of Stokes' 8πηR³Ω and this term the missing 1/3; for a free sphere in a
// fluid rotating at Ω it turns the spin 1.5 Ω of the Morris traction into Ω.
//
// "symmetric_stress" (default) adds −2 η V ω to every body the fluid touches (one coupling contact or more);
// "morris" (the paper's) leaves the reactions alone. The fluid's own equations are the same for both: only
// the body's torque changes. It assumes the whole surface is wetted: a body partly out of the fluid (or
// pressed on another over a large face) gets too much of it.
#pragma once

#include <Eigen/Core>
#include <string_view>

namespace demsph::kernels {

/// How the fluid's viscous torque on a body is formed (model.coupling_torque).
enum class CouplingTorque {
  SymmetricStress,  ///< "symmetric_stress": the couplings' reactions plus −2 η V ω (ours, the default)
  Morris,           ///< "morris": the couplings' reactions only (the paper's)
};

inline constexpr std::string_view couplingTorqueName(CouplingTorque t) {
  return t == CouplingTorque::Morris ? "morris" : "symmetric_stress";
}

/// −2 η V ω [N m]: the torque of the traction η n × ω over the closed surface of a body of volume V [m³]
/// rotating at ω [rad/s] in a fluid of viscosity η [Pa s].
inline Eigen::Vector3d symmetricStressTorque(double eta, double volume, const Eigen::Vector3d& omega) {
  return -2.0 * eta * volume * omega;
}

}  // namespace demsph::kernels
