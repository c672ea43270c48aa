// The SPH–polyhedron coupling loop (Nassauer, Liedke & Kuna 2016, §4; doi 10.1007/s40571-015-0097-9),
// written once for every wall coupling (kernels/coupling) and smoothing kernel:
//
//   broad phase   the fluid particles binned in a cell grid of width >= the support q_s h; for each body,
//                 the cells within its bounding radius + q_s h of its centroid (periodic images by minimum
//                 image), the particles within that distance;
//   contact       geometry::closestPoint on the body's world shape; no contact beyond q_s h. Bodies are
//                 grouped in assemblies (a tiled wall, cases::TileDef): a particle gets one contact per
//                 assembly, the closest point over its members; a free grain is an assembly of one;
//   law           WallCoupling::acceleration on the WallContact (distance clamped at kMinDistanceOverL · l,
//                 normal from the surface to the particle, velocity relative to the surface point v + ω × r);
//   reaction      −m a on the body at the surface point: a force and a torque about its centroid, summed
//                 per body and handed to the DEM by addReactions (after the DEM's own force evaluation);
//                 with CouplingTorque::SymmetricStress, plus −2 η V ω on each body with a contact
//                 (kernels/coupling/coupling_torque.hpp: the part of the Newtonian traction they miss).
//
// A particle on or inside a body (signed distance <= 1e-12 l) gets the largest repulsion (δ = δ_min) along
// the outward normal of the face it is nearest to (on an edge or a vertex: away from the centroid): it is
// pushed out, never given a NaN; such particles are counted (insideCount).
//
// Called from FluidSolver::step through its `external` hook: positions at t + dt, velocities v_est, the
// bodies at t + dt (the DEM drifted first).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "coupling/dem_side.hpp"
#include "geometry/closest_point.hpp"
#include "kernels/coupling/coupling_torque.hpp"
#include "kernels/coupling/virtual_particle.hpp"
#include "sph/domain.hpp"
#include "sph/fluid_state.hpp"

namespace demsph::coupling {

template <kernels::SmoothingKernel Kernel, class Wall, class Real>
class FluidBodyCoupling {
 public:
  using Vec = sph::Vec3T<Real>;

  /// `assemblyOf[i]`: the assembly of body i (consecutive integers from 0); `torque`: model.coupling_torque.
  FluidBodyCoupling(const kernels::WallFluid& fluid, const sph::Domain& domain, std::vector<std::uint32_t> assemblyOf,
                    kernels::CouplingTorque torque)
      : fluid_(fluid),
        torqueModel_(torque),
        params_(Wall::template make<Kernel>(fluid)),
        domain_(domain),
        cutoff_(Kernel::support * fluid.h),
        minDistance_(kernels::kMinDistanceOverL * fluid.spacing) {
    std::uint32_t count = 0;
    for (std::uint32_t a : assemblyOf) count = std::max(count, a + 1);
    members_.resize(count);
    for (std::uint32_t i = 0; i < assemblyOf.size(); ++i) members_[assemblyOf[i]].push_back(i);
    force_.assign(assemblyOf.size(), Vec3::Zero());
    torque_.assign(assemblyOf.size(), Vec3::Zero());
  }

  /// Add the wall accelerations to state.a; record the reactions on the bodies.
  void apply(const DemSide& dem, sph::FluidState<Real>& state, const std::vector<Vec>& vel) {
    const auto bodies = dem.bodies();
    std::fill(force_.begin(), force_.end(), Vec3::Zero());
    std::fill(torque_.begin(), torque_.end(), Vec3::Zero());
    wetted_.assign(force_.size(), 0);
    contacts_ = 0;
    inside_ = 0;
    buildGrid(state.x);
    const std::size_t n = state.size();
    if (stamp_.size() != n) {
      stamp_.assign(n, 0);
      best_.resize(n);
      generation_ = 0;
    }
    const double m = double(state.mass);
    for (const std::vector<std::uint32_t>& assembly : members_) {
      ++generation_;
      touched_.clear();
      for (std::uint32_t bi : assembly) search(bi, bodies[bi], dem.worldShape(bi), state.x);
      for (std::uint32_t p : touched_) {
        const Best& b = best_[p];
        const dem::RigidBody& body = bodies[b.body].body;
        Vec3 normal;
        const Vec3 toParticle = b.particle - b.point;
        if (b.signedDistance > 1e-12 * fluid_.spacing) {
          normal = toParticle / b.signedDistance;
        } else {
          ++inside_;
          const double len = toParticle.norm();
          if (len > 1e-12 * fluid_.spacing)
            normal = -toParticle / len;  // inside: out through the nearest face
          else if (b.faceNormal.squaredNorm() > 0.0)
            normal = b.faceNormal;  // on a face: its outward normal
          else {
            const Vec3 r = b.particle - body.x;  // on an edge or a vertex: away from the centroid
            normal = r.norm() > 0.0 ? Vec3(r.normalized()) : Vec3::UnitY();
          }
        }
        const Vec3 lever = b.point - body.x;
        const Vec3 vSurface = body.v + body.omega().cross(lever);
        kernels::WallContact c;
        c.distance = std::max(b.signedDistance, minDistance_);
        c.normal = normal;
        c.relativeVelocity = vel[p].template cast<double>() - vSurface;
        c.density = double(state.rho[p]);
        const Vec3 a = Wall::template acceleration<Kernel>(params_, c);
        state.a[p] += a.cast<Real>();
        const Vec3 onBody = -m * a;
        force_[b.body] += onBody;
        torque_[b.body] += lever.cross(onBody);
        wetted_[b.body] = 1;
        ++contacts_;
      }
    }
    if (torqueModel_ == kernels::CouplingTorque::SymmetricStress)
      for (std::size_t i = 0; i < bodies.size(); ++i)
        if (wetted_[i])
          torque_[i] += kernels::symmetricStressTorque(fluid_.eta, bodies[i].local.volume(), bodies[i].body.omega());
  }

  /// Hand the reactions of the last apply to the DEM (after its computeForces).
  void addReactions(DemSide& dem) const {
    for (std::size_t i = 0; i < force_.size(); ++i) dem.addLoad(i, force_[i], torque_[i]);
  }

  /// Fluid force [N] and torque about the centroid [N m] on body i in the last apply.
  const Vec3& fluidForce(std::size_t i) const { return force_[i]; }
  const Vec3& fluidTorque(std::size_t i) const { return torque_[i]; }
  /// Particle–assembly contacts of the last apply [-].
  std::size_t contactCount() const { return contacts_; }
  /// Particles on or inside a solid in the last apply (one per particle and assembly) [-].
  std::size_t insideCount() const { return inside_; }
  double cutoff() const { return cutoff_; }

 private:
  struct Best {
    std::uint32_t body = 0;
    double signedDistance = 0.0;
    Vec3 point = Vec3::Zero();     ///< surface point, in the frame of the body's world shape [m]
    Vec3 particle = Vec3::Zero();  ///< the particle's image next to the body [m]
    Vec3 faceNormal = Vec3::Zero();  ///< outward unit normal of the face the point lies on (0: edge, vertex)
  };

  void buildGrid(const std::vector<Vec>& x) {
    for (int k = 0; k < 3; ++k) {
      const double len = domain_.hi[k] - domain_.lo[k];
      dims_[k] = std::max(1, static_cast<int>(std::floor(len / cutoff_)));
      width_[k] = len / dims_[k];
    }
    const std::size_t cells = std::size_t(dims_[0]) * dims_[1] * dims_[2];
    cellStart_.assign(cells + 1, 0);
    cellOf_.resize(x.size());
    for (std::size_t p = 0; p < x.size(); ++p) {
      std::array<int, 3> c;
      for (int k = 0; k < 3; ++k)
        c[k] = std::clamp(static_cast<int>(std::floor((double(x[p][k]) - domain_.lo[k]) / width_[k])), 0,
                          dims_[k] - 1);
      cellOf_[p] = std::uint32_t((c[2] * dims_[1] + c[1]) * dims_[0] + c[0]);
      ++cellStart_[cellOf_[p] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
    items_.resize(x.size());
    fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t p = 0; p < x.size(); ++p) items_[fill_[cellOf_[p]]++] = std::uint32_t(p);
  }

  /// The cell range along axis k that holds every point within `reach` of coordinate c (periodic axes:
  /// possibly wrapping; the caller takes indices modulo dims).
  void range(int k, double c, double reach, int& first, int& last) const {
    first = static_cast<int>(std::floor((c - reach - domain_.lo[k]) / width_[k]));
    last = static_cast<int>(std::floor((c + reach - domain_.lo[k]) / width_[k]));
    if (domain_.periodic[k]) {
      if (last - first + 1 >= dims_[k]) {
        first = 0;
        last = dims_[k] - 1;
      }
    } else {
      first = std::clamp(first, 0, dims_[k] - 1);
      last = std::clamp(last, 0, dims_[k] - 1);
    }
  }

  void search(std::uint32_t bi, const dem::DemBody& body, const geometry::ConvexPolyhedron& shape,
              const std::vector<Vec>& x) {
    const Vec3 centre = body.body.x;
    const double radius = body.local.boundingRadius();
    const double reach = radius + cutoff_;
    std::array<int, 3> lo, hi;
    for (int k = 0; k < 3; ++k) range(k, centre[k], reach, lo[k], hi[k]);
    auto wrapIndex = [&](int i, int k) { return ((i % dims_[k]) + dims_[k]) % dims_[k]; };
    for (int cz = lo[2]; cz <= hi[2]; ++cz)
      for (int cy = lo[1]; cy <= hi[1]; ++cy)
        for (int cx = lo[0]; cx <= hi[0]; ++cx) {
          const std::size_t cell =
              (std::size_t(wrapIndex(cz, 2)) * dims_[1] + wrapIndex(cy, 1)) * dims_[0] + wrapIndex(cx, 0);
          for (std::uint32_t s = cellStart_[cell]; s < cellStart_[cell + 1]; ++s) {
            const std::uint32_t p = items_[s];
            const Vec3 d = domain_.minimumImage<double>(x[p].template cast<double>() - centre);
            const double dn = d.norm();
            if (dn > reach) continue;
            const bool seen = stamp_[p] == generation_;
            if (seen && dn - radius >= best_[p].signedDistance) continue;  // this body cannot be closer
            const Vec3 xp = centre + d;
            const geometry::SurfacePoint sp = geometry::closestPoint(shape, xp);
            if (sp.signedDistance > cutoff_) continue;
            if (seen && sp.signedDistance >= best_[p].signedDistance) continue;
            if (!seen) {
              stamp_[p] = generation_;
              touched_.push_back(p);
            }
            const Vec3 faceNormal = sp.feature == geometry::Feature::Face && sp.index >= 0
                                        ? Vec3(shape.faces()[std::size_t(sp.index)].plane.normal)
                                        : Vec3::Zero();
            best_[p] = Best{bi, sp.signedDistance, sp.point, xp, faceNormal};
          }
        }
  }

  kernels::WallFluid fluid_;
  kernels::CouplingTorque torqueModel_;
  typename Wall::template Params<Kernel> params_;
  sph::Domain domain_;
  double cutoff_, minDistance_;
  std::vector<std::vector<std::uint32_t>> members_;  ///< bodies of each assembly
  std::vector<Vec3> force_, torque_;                 ///< per body
  std::size_t contacts_ = 0, inside_ = 0;
  // Grid (rebuilt every apply).
  std::array<int, 3> dims_{1, 1, 1};
  std::array<double, 3> width_{1, 1, 1};
  std::vector<std::uint32_t> cellStart_, cellOf_, items_, fill_;
  // Per-particle best contact within the current assembly (valid where stamp_ == generation_).
  std::vector<std::uint64_t> stamp_;
  std::uint64_t generation_ = 0;
  std::vector<Best> best_;
  std::vector<char> wetted_;  ///< per body: a contact in the last apply
  std::vector<std::uint32_t> touched_;
};

}  // namespace demsph::coupling
