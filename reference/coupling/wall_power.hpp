// The power of a wall coupling's pair terms (the power_balance monitor; docs/validation.md "Power balance"):
// for each fluid particle a and body surface point s it meets, −m a_as·(v_a − v_s), a_as the acceleration
// the coupling gives a, v_s the body's velocity at the point. The viscous part of a_as (the Morris term
// against the wall or its dummy particles, linear in the velocities) gives the dissipation; the rest
// (pressure, the contact-law couplings' repulsion) the fluid's compression at the walls. Evaluated apart
// from the coupling's loop, at a sample, with the velocities then.
#pragma once

namespace demsph::coupling {

/// The wall terms' powers [W]: the energy per unit time they take from the fluid and the bodies together.
struct WallPower {
  double viscous = 0.0;  ///< Σ −m a^visc·(v_a − v_s) (+ 2 η V |ω|² per wetted body with symmetric_stress)
  double other = 0.0;  ///< Σ −m (a − a^visc)·(v_a − v_s)
};

}  // namespace demsph::coupling
