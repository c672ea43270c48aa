// Morris viscosity (Morris, Fox & Zhu, J. Comput. Phys. 136 (1997) 214, doi 10.1006/jcph.1997.5776, Eq. 8;
// Nassauer, Liedke & Kuna 2016, Eqs. 18–19). The viscous acceleration of particle a from particle b:
//   dv_a/dt += m_b (η_a + η_b) (r_ab · ∇_a W_ab) / (ρ_a ρ_b (r_ab² + 0.01 h²)) · v_ab
// with r_ab·∇_a W_ab = r · dW/dr. The +0.01 h² regularisation is Morris's (the paper does not say):
// kRegularisation below.
// Antisymmetric in a ↔ b with the masses swapped: momentum is conserved pair by pair.
#pragma once

#include <Eigen/Core>
#include <string_view>

namespace demsph::kernels {

struct MorrisViscosity {
  static constexpr std::string_view name = "morris";
  struct Params {
    double eta = 1e-3;  ///< dynamic viscosity η [Pa s]
  };
  /// The pair data a viscosity term may use (all SI).
  template <class Real>
  struct Pair {
    Real mb, rhoA, rhoB;            ///< mass of b [kg], densities [kg/m³]
    Eigen::Matrix<Real, 3, 1> rab;  ///< r_a − r_b [m]
    Eigen::Matrix<Real, 3, 1> vab;  ///< v_a − v_b [m/s]
    Real r, dWdr, h;                ///< |r_ab| [m], dW/dr [1/m⁴], smoothing length [m]
    Real c;                         ///< speed of sound [m/s]
  };
  /// ε of the regularisation r² + ε h² [-] (Morris et al. 1997; the paper does not say). The one place it is
  /// written: the pair term below, the column form of the fluid's fast pair loop
  /// (reference/sph/fluid_solver.hpp) and the virtual-particle and wall-integral couplings
  /// (kernels/coupling/virtual_particle.hpp) all use it.
  static constexpr double kRegularisation = 0.01;
  /// ε h² [m²] for the smoothing length h [m].
  template <class Real>
  static Real regularisation(Real h) {
    return Real(kRegularisation) * h * h;
  }
  /// The pair's two scalars, from one division 1/(r (r² + ε h²)): F = (dW/dr)/r [1/m⁵], so that
  /// ∇_a W_ab = F r_ab (the pressure and continuity terms use it too), and G = r (dW/dr)/(r² + ε h²) [1/m⁵],
  /// so that the Morris term is dv_a/dt = m_b (η_a + η_b) G/(ρ_a ρ_b) v_ab. r2 = r² [m²], epsH2 = ε h² [m²].
  template <class Real>
  struct Factors {
    Real F, G;
  };
  template <class Real>
  static Factors<Real> factors(Real r2, Real r, Real dWdr, Real epsH2) {
    const Real denom = Real(1) / (r * (r2 + epsH2));
    return {dWdr * ((r2 + epsH2) * denom), dWdr * r2 * denom};
  }
  /// Acceleration of a [m/s²]; the acceleration of b is −(m_a/m_b) times it.
  template <class Real>
  static Eigen::Matrix<Real, 3, 1> acceleration(const Params& p, const Pair<Real>& q) {
    const Real eta = Real(p.eta);
    const Real G = factors(q.r * q.r, q.r, q.dWdr, regularisation(q.h)).G;
    return (q.mb * (eta + eta) * G / (q.rhoA * q.rhoB)) * q.vab;
  }
  /// Kinematic viscosity the term models [m²/s] (for the viscous time-step limit).
  static double kinematicViscosity(const Params& p, double rho0, double /*h*/, double /*c*/) {
    return p.eta / rho0;
  }
};

}  // namespace demsph::kernels
