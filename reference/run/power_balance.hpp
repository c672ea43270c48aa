// The terms of the power_balance monitor (docs/case-format.md; docs/validation.md "Power balance"), from
// the state at a sample, in passes of their own (never in the solvers' pair loops, which they leave alone).
//
// For the semi-discrete equations (method.md §3: continuity Eq. 16, momentum Eqs. 15 and 18; the DEM of §2)
// the kinetic energy E_f = Σ ½ m v² of the fluid and E_b of the free bodies change as
//   dE_f/dt + dE_b/dt = P_in − D_visc − Π − D_contact − P_elastic,
// with, over the unordered fluid pairs (i, j) (a_ij = a_ij^P + a_ij^V the pair's acceleration of i, −a_ij
// that of j, equal masses m):
//   D_visc    = Σ −m a_ij^V·v_ij, for Morris' term 2 η m² (r W'/(r² + ε h²))/(ρ_i ρ_j) |v_ij|² ≥ 0, r W' < 0,
//               plus the coupling's wall pairs with the wall's velocity (coupling/wall_power.hpp);
//   Π         = Σ −m a_ij^P·v_ij = Σ_i m (p_i/ρ_i²) dρ_i/dt (Eq. 16): the rate of the EOS's elastic energy
//               Σ m ∫ p/ρ² dρ, plus the wall pairs' pressure (and repulsion) terms;
//   D_contact = the contacts' damping and friction, P_elastic their elastic part (dem::ContactPower);
//   P_in      = −Σ over the bodies that are not free (F·v + T·ω): the power the prescribed bodies put in, F
//               and T the fluid's and the contacts' force and torque on them.
// No gravity and no mean pressure gradient enter the balance (the slurry has neither); their work is not a
// column.
#pragma once

#include <cstddef>

#include "coupling/dem_side.hpp"
#include "coupling/wall_power.hpp"
#include "kernels/smoothing/kernel.hpp"
#include "kernels/viscosity/morris.hpp"
#include "sph/domain.hpp"
#include "sph/fluid_state.hpp"
#include "sph/neighbour_search.hpp"

namespace demsph::run {

/// What the power_balance monitor takes from the fluid and the contacts at a sample (DemMonitorSet adds P_in
/// and E_b from the bodies).
struct PowerTerms {
  double viscous = 0.0;       ///< D_visc [W]
  double compression = 0.0;   ///< Π [W]
  double kineticFluid = 0.0;  ///< E_f [J]
  dem::ContactPower contact;  ///< [W]
};

/// The fluid pairs' part of D_visc and Π [W] (the header comment), by a cell list over the state, in double.
struct FluidPairPower {
  double viscous = 0.0, compression = 0.0;
};
template <class Kernel, class Real>
FluidPairPower fluidPairPower(const sph::FluidState<Real>& s, const sph::Domain& domain, double h,
                              double eta) {
  FluidPairPower out;
  sph::CellList<Real> cells;
  cells.build(s.x, domain, Real(Kernel::support * h));
  const double m = double(s.mass), epsH2 = kernels::MorrisViscosity::regularisation(h);
  cells.forEachPair(s.x, [&](std::size_t i, std::size_t j, const sph::Vec3T<Real>& dr, Real r2r) {
    if (!(r2r > Real(0))) return;
    const Eigen::Vector3d d = dr.template cast<double>();
    const double r2 = d.squaredNorm(), r = std::sqrt(r2);
    const double dWdr = kernels::kernelDWdr<Kernel>(r, h);
    const double rhoI = double(s.rho[i]), rhoJ = double(s.rho[j]);
    const Eigen::Vector3d vij = (s.v[i] - s.v[j]).template cast<double>();
    // Morris (Eq. 18): a_ij^V = m 2η r W'/(ρ_i ρ_j (r² + ε h²)) v_ij; pressure (Eq. 15) along ∇_i W = (W'/r)
    // d.
    out.viscous -= m * m * 2.0 * eta * r * dWdr / (rhoI * rhoJ * (r2 + epsH2)) * vij.squaredNorm();
    const double pTerm = double(s.p[i]) / (rhoI * rhoI) + double(s.p[j]) / (rhoJ * rhoJ);
    out.compression += m * m * pTerm * (dWdr / r) * d.dot(vij);
  });
  return out;
}

/// The monitor's terms for a coupled run: the fluid pairs, the coupling's wall pairs (its wallPower), the
/// fluid's kinetic energy and the contacts' powers.
template <class Kernel, class Coupling, class Real>
PowerTerms powerTerms(const sph::FluidState<Real>& s, const sph::Domain& domain, double h, double eta,
                      const Coupling& coupling, const coupling::DemSide& dem) {
  const FluidPairPower pairs = fluidPairPower<Kernel>(s, domain, h, eta);
  const coupling::WallPower walls = coupling.wallPower(dem, s);
  PowerTerms t;
  t.viscous = pairs.viscous + walls.viscous;
  t.compression = pairs.compression + walls.other;
  for (const sph::Vec3T<Real>& v : s.v) t.kineticFluid += 0.5 * double(s.mass) * double(v.squaredNorm());
  t.contact = dem.contactPower();
  return t;
}

}  // namespace demsph::run
