// The dummy-particle wall coupling ("dummy_particles"): solid bodies carry particles that the fluid sees as
// neighbours (Adami, Hu & Adams, "A generalized wall boundary condition for smoothed particle hydrodynamics",
// J. Comput. Phys. 231 (2012) 7057, doi 10.1016/j.jcp.2012.05.005, Eqs. 22–28; the same idea is DualSPHysics'
// mDBC, English et al., Comp. Part. Mech. 2022, and Chrono::FSI's Adami boundary). Not in Nassauer, Liedke &
// Kuna 2016, whose coupling is virtual_particle.hpp.
//
// Each body carries a shell of particles w under its surface, at least one kernel support deep, generated
// once per shape in the body frame (geometry/shell_particles.hpp: pieces of a lattice of spacing l, each of
// volume V_w) and moved rigidly with it. At every rate evaluation, with the sums over the fluid particles f
// within the support of w (W_wf = W(|x_w − x_f|)):
//   pressure      p_w = [Σ_f p_f W_wf + (g − a_w)·Σ_f ρ_f (x_w − x_f) W_wf] / Σ_f W_wf          (Adami Eq.
//   27)
//                 (g the fluid's body force per unit mass, a_w the acceleration of the body at x_w: the
//                 hydrostatic and inertial part of the pressure continued into the wall);
//   density       ρ_w = EOS⁻¹(p_w), mass m_w = ρ_w V_w;                                           (Adami Eq.
//   28) velocity      the no-slip velocity the viscous term sees, ṽ_w = 2 v_wall − Σ_f v_f W_wf / Σ_f W_wf
//                 + ω × Σ_f (x_f − x_w) W_wf / Σ_f W_wf, with v_wall = v + ω × r of the body at w: Adami's
//                 Eq. 23 in the body's rigid frame (dummyNoSlipVelocity says why the last term);
// and w enters the fluid's sums like a fluid neighbour:
//   momentum      dv_a/dt += −m_w (p_a/ρ_a² + p_w/ρ_w²) ∇_a W_aw + Morris(m_w, ρ_a, ρ_w, v_a − ṽ_w)  (Eqs.
//   15, 18) continuity    dρ_a/dt += m_w (v_a − v_wall)·∇_a W_aw (Eq. 16)
// (the wall's own velocity in the continuity: the fluid is not to enter the moving wall). The body feels
// minus each pair force on the fluid, at its particle w: F = −Σ m_a (dv_a/dt)_w, T = Σ (x_w − c) × (−m_a
// (dv_a/dt)_w); Newton's third law and the balance of the pair torques hold to round-off.
// A dummy particle with no fluid within its support has no pressure, density or velocity of its own and
// enters no sum.
#pragma once

#include <Eigen/Core>
#include <string_view>

namespace demsph::kernels {

struct DummyParticleWall {
  static constexpr std::string_view name = "dummy_particles";

  /// The fluid's lattice sites the case builder keeps near a body: those more than this × l outside it [-].
  /// The dummy particles fill the body from its surface inward, so the fluid starts at the surface (the
  /// contact-law couplings keep l/2 off it, the rest distance of their repulsion at zero pressure).
  static constexpr double kFluidStandOffOverL = 0.0;
};

/// The sums over a dummy particle's fluid neighbours from which its state follows (Adami Eqs. 22–28).
struct DummySums {
  double w = 0.0;                                   ///< Σ W_wf [1/m³]
  double pw = 0.0;                                  ///< Σ p_f W_wf [Pa/m³]
  Eigen::Vector3d rhoRw = Eigen::Vector3d::Zero();  ///< Σ ρ_f (x_w − x_f) W_wf [kg/m⁵]
  Eigen::Vector3d vw = Eigen::Vector3d::Zero();     ///< Σ v_f W_wf [m/s /m³]
  Eigen::Vector3d rw = Eigen::Vector3d::Zero();     ///< Σ (x_f − x_w) W_wf [1/m²]

  void add(double W, double p, double rho, const Eigen::Vector3d& xwMinusXf, const Eigen::Vector3d& v) {
    w += W;
    pw += p * W;
    rhoRw += (rho * W) * xwMinusXf;
    vw += W * v;
    rw -= W * xwMinusXf;
  }
};

/// Adami Eq. 27: the dummy particle's pressure [Pa] from its sums, the fluid's body force per unit mass g and
/// the wall's acceleration a_w [m/s²]. Requires sums.w > 0.
inline double dummyPressure(const DummySums& s, const Eigen::Vector3d& g, const Eigen::Vector3d& aWall) {
  return (s.pw + (g - aWall).dot(s.rhoRw)) / s.w;
}

/// The velocity the viscous term sees at a no-slip wall [m/s]: the Shepard mean of the fluid's velocity
/// relative to the body's rigid motion, mirrored. Adami's Eq. 23 mirrors v_f − v_wall(x_w), the fluid's
/// velocity relative to the wall's at the dummy particle; here each fluid particle's velocity is taken
/// relative to the body's rigid motion at its own position, v_body(x_f) = v_wall(x_w) + ω × (x_f − x_w):
///   ṽ_w = v_wall − Σ_f (v_f − v_body(x_f)) W_wf / Σ_f W_wf = 2 v_wall − Σ v_f W / Σ W + ω × Σ (x_f − x_w) W
///   / Σ W.
/// For a translating wall the two are the same; for a rotating one only this form gives a fluid that rotates
/// rigidly with the body a no-slip velocity equal to the body's own (ω × r at w), so that it feels no viscous
/// force from it (Adami's form gives it ω × (x_w − x̄_f), x̄_f the Shepard centroid of the neighbours: a
/// spurious drag, up to |ω| × 2.5 l on the dummy particles deep in a small grain). Requires sums.w > 0.
inline Eigen::Vector3d dummyNoSlipVelocity(const DummySums& s, const Eigen::Vector3d& vWall,
                                           const Eigen::Vector3d& omega) {
  return 2.0 * vWall - s.vw / s.w + omega.cross(s.rw / s.w);
}

/// The symmetric pressure term of Eq. 15 on particle a from a neighbour b [m/s²]: −m_b (p_a/ρ_a² + p_b/ρ_b²)
/// ∇_a W_ab; the acceleration of b is −(m_a/m_b) times it.
template <class Vec, class Real>
inline Vec pressureAcceleration(Real mb, Real pa, Real rhoA, Real pb, Real rhoB, const Vec& gradW) {
  return (-mb * (pa / (rhoA * rhoA) + pb / (rhoB * rhoB))) * gradW;
}

}  // namespace demsph::kernels
