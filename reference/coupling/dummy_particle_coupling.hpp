// The coupling loop of the dummy-particle wall coupling (kernels/coupling/dummy_particles.hpp; Adami, Hu &
// Adams 2012): the bodies' shell particles as neighbours of the fluid. The same interface as
// FluidBodyCoupling (apply, addReactions, the reactions and counts), so the coupled step loop runs either.
//
// Per apply (the fluid's rate evaluation at t + dt, bodies at t + dt):
//   place     every body's shell particles: x_w = x + R r_w (wrapped into the periodic box), the wall's
//   velocity
//             v + ω × r and acceleration a + α × r + ω × (ω × r) at each (a, α of a free body from its last
//             force evaluation; zero for fixed and prescribed bodies, but the centripetal term);
//   pairs     for each fluid particle, its dummy neighbours closer than the support, in a fixed order (CSR by
//             fluid particle, then the same pairs by dummy particle), from a candidate list of the dummy
//             particles within the support plus a skin (0.3 h), listed through a cell grid of the dummy
//             particles and listed again when fluid and dummy particles have moved more than half the skin;
//   state     each dummy particle's pressure, density and no-slip velocity from its fluid neighbours;
//   fluid     each fluid particle's pressure, viscous and continuity terms from its dummy neighbours (a
//   gather:
//             every sum runs in the fixed pair order, so the result does not depend on how the loop is
//             split);
//   bodies    the force on each dummy particle, minus the sum of its pair forces on the fluid (a gather over
//             its pairs), then the force and torque about the centroid of each body (in particle order).
// With CouplingTorque::SymmetricStress, −2 η V ω is added to each body with a fluid neighbour
// (kernels/coupling/ coupling_torque.hpp; docs/coupling.md says why it applies here as to the other
// couplings). Fluid particles inside a body (its planes, by minimum image) are counted (insideCount), not
// pushed: the dummy particles' pressure keeps the fluid out.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "coupling/dem_side.hpp"
#include "coupling/wall_power.hpp"
#include "geometry/shell_particles.hpp"
#include "kernels/coupling/coupling_torque.hpp"
#include "kernels/coupling/dummy_particles.hpp"
#include "kernels/coupling/virtual_particle.hpp"
#include "kernels/smoothing/kernel.hpp"
#include "kernels/viscosity/morris.hpp"
#include "sph/domain.hpp"
#include "sph/fluid_state.hpp"

namespace demsph::coupling {

template <kernels::SmoothingKernel Kernel, class Eos, class Real>
class DummyParticleCoupling {
 public:
  using Vec = sph::Vec3T<Real>;

  /// `assemblyOf[i]`: the group of body i (bodies of one group share their shape, so their shells are made
  /// once); `eos`: the fluid's; `bodyForce`: the fluid's body force per unit mass g [m/s²]; `dem`: the bodies
  /// (their shapes in the body frame).
  DummyParticleCoupling(const kernels::WallFluid& fluid, const sph::Domain& domain,
                        const std::vector<std::uint32_t>& assemblyOf, kernels::CouplingTorque torque,
                        const typename Eos::Params& eos, const Vec3& bodyForce, const DemSide& dem)
      : fluid_(fluid),
        torqueModel_(torque),
        eos_(eos),
        g_(bodyForce),
        domain_(domain),
        cutoff_(Kernel::support * fluid.h),
        skin_(kSkinOverH * fluid.h) {
    const auto bodies = dem.bodies();
    const double depth = cutoff_ + 0.5 * fluid.spacing;
    std::vector<std::vector<geometry::ShellParticle>> shells;
    std::vector<std::int64_t> shellOfGroup;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const std::uint32_t group = i < assemblyOf.size() ? assemblyOf[i] : std::uint32_t(i);
      if (shellOfGroup.size() <= group) shellOfGroup.resize(group + 1, -1);
      if (shellOfGroup[group] < 0) {
        shellOfGroup[group] = std::int64_t(shells.size());
        shells.push_back(geometry::shellParticles(bodies[i].local, fluid.spacing, depth));
      }
      const auto& shell = shells[std::size_t(shellOfGroup[group])];
      firstOf_.push_back(std::uint32_t(local_.size()));
      for (const geometry::ShellParticle& p : shell) {
        local_.push_back(p.position);
        volume_.push_back(p.volume);
        bodyOf_.push_back(std::uint32_t(i));
      }
    }
    firstOf_.push_back(std::uint32_t(local_.size()));
    const std::size_t nw = local_.size();
    xw_.resize(nw);
    lever_.resize(nw);
    vWall_.resize(nw);
    aWall_.resize(nw);
    pW_.assign(nw, 0.0);
    rhoW_.assign(nw, 0.0);
    vNoSlip_.assign(nw, Vec3::Zero());
    dry_.assign(nw, 1);
    fw_.assign(nw, Vec3::Zero());
    force_.assign(bodies.size(), Vec3::Zero());
    torque_.assign(bodies.size(), Vec3::Zero());
    omegaOf_.assign(bodies.size(), Vec3::Zero());
    wetted_.assign(bodies.size(), 0);
  }

  /// Add the dummy particles' terms to state.a and state.drho; record the reactions on the bodies.
  void apply(const DemSide& dem, sph::FluidState<Real>& state, const std::vector<Vec>& vel) {
    const auto bodies = dem.bodies();
    place(bodies);
    findPairs(state.x);
    dummyState(state, vel);
    fluidTerms(state, vel);
    reactions(bodies);
  }

  /// Hand the reactions of the last apply to the DEM (after its computeForces).
  void addReactions(DemSide& dem) const {
    for (std::size_t i = 0; i < force_.size(); ++i) dem.addLoad(i, force_[i], torque_[i]);
  }

  /// Fluid force [N] and torque about the centroid [N m] on body i in the last apply.
  const Vec3& fluidForce(std::size_t i) const { return force_[i]; }
  const Vec3& fluidTorque(std::size_t i) const { return torque_[i]; }
  /// Fluid–dummy pairs within the support in the last apply [-].
  std::size_t contactCount() const { return pairA_.size(); }
  /// Fluid particles inside a body in the last apply [-].
  std::size_t insideCount() const { return inside_; }
  double cutoff() const { return cutoff_; }
  /// Candidate-list builds since construction [-]: the list (dummy particles within the cutoff plus a skin of
  /// kSkinOverH h of each fluid particle) is rebuilt when the particles have moved more than half the skin.
  std::size_t listBuilds() const { return listBuilds_; }
  static constexpr double kSkinOverH = 0.3;

  /// The dummy particles: count, and in the last apply their world positions [m], pressures [Pa] and whether
  /// each had a fluid neighbour.
  std::size_t dummyCount() const { return local_.size(); }
  const std::vector<Vec3>& dummyPositions() const { return xw_; }
  const std::vector<double>& dummyPressures() const { return pW_; }
  const std::vector<double>& dummyVolumes() const { return volume_; }
  /// The no-slip velocities the viscous term saw, and the wall's velocity, at each dummy particle [m/s].
  const std::vector<Vec3>& dummyNoSlipVelocities() const { return vNoSlip_; }
  const std::vector<Vec3>& dummyWallVelocities() const { return vWall_; }
  /// The body dummy particle w belongs to [-].
  std::uint32_t bodyOf(std::size_t w) const { return bodyOf_[w]; }
  bool dry(std::size_t w) const { return dry_[w] != 0; }

  /// The dummy particles' pair powers (wall_power.hpp) [W] for the pairs of the last apply, at the fluid's
  /// and the bodies' present velocities, densities and pressures (the dummy particles' own state, p_w, ρ_w
  /// and the no-slip velocity, is the last apply's). A pass apart from apply; serial.
  WallPower wallPower(const DemSide& dem, const sph::FluidState<Real>& state) const {
    const auto bodies = dem.bodies();
    const double h = fluid_.h, m = fluid_.mass;
    const kernels::MorrisViscosity::Params visc{fluid_.eta};
    WallPower power;
    const std::size_t n = std::min(state.size(), pairStart_.empty() ? 0 : pairStart_.size() - 1);
    for (std::size_t a = 0; a < n; ++a) {
      const double pa = double(state.p[a]), rhoA = double(state.rho[a]);
      const Vec3 va = state.v[a].template cast<double>();
      for (std::uint32_t k = pairStart_[a]; k < pairStart_[a + 1]; ++k) {
        const std::uint32_t w = pairW_[k];
        const dem::RigidBody& b = bodies[bodyOf_[w]].body;
        const Vec3 vrel = va - (b.v + b.omega().cross(lever_[w]));
        const Vec3& d = pairD_[k];
        const double r = d.norm();
        const double dWdr = kernels::kernelDWdr<Kernel>(r, h);
        const double mw = rhoW_[w] * volume_[w];
        const Vec3 aP = kernels::pressureAcceleration(mw, pa, rhoA, pW_[w], rhoW_[w], Vec3((dWdr / r) * d));
        const kernels::MorrisViscosity::Pair<double> pv{mw, rhoA, rhoW_[w], d,  Vec3(va - vNoSlip_[w]),
                                                        r,  dWdr, h,        0.0};
        power.viscous -= m * kernels::MorrisViscosity::acceleration(visc, pv).dot(vrel);
        power.other -= m * aP.dot(vrel);
      }
    }
    if (torqueModel_ == kernels::CouplingTorque::SymmetricStress)
      for (std::size_t i = 0; i < bodies.size() && i < wetted_.size(); ++i)
        if (wetted_[i])
          power.viscous -=
              kernels::symmetricStressTorque(fluid_.eta, bodies[i].local.volume(), bodies[i].body.omega())
                  .dot(bodies[i].body.omega());
    return power;
  }

 private:
  void place(std::span<const dem::DemBody> bodies) {
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const dem::RigidBody& b = bodies[i].body;
      const geometry::Mat3 R = b.q.toRotationMatrix();
      const Vec3 omega = b.omega();
      omegaOf_[i] = omega;
      Vec3 a = Vec3::Zero(), alpha = Vec3::Zero();
      if (b.motion == dem::Motion::Free) {  // the last force evaluation's accelerations
        a = b.force / b.mass;
        alpha = b.inverseInertiaWorld() * (b.torque - omega.cross(b.L));
      }
      for (std::uint32_t w = firstOf_[i]; w < firstOf_[i + 1]; ++w) {
        const Vec3 r = R * local_[w];
        lever_[w] = r;
        Vec3 x = b.x + r;
        domain_.wrap<double>(x);
        xw_[w] = x;
        vWall_[w] = b.v + omega.cross(r);
        aWall_[w] = a + alpha.cross(r) + omega.cross(omega.cross(r));
      }
    }
  }

  std::array<int, 3> cellOf(const Vec3& x) const {
    std::array<int, 3> c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>(std::floor((x[k] - gridLo_[k]) / width_[k])), 0, dims_[k] - 1);
    return c;
  }
  std::size_t cellIndex(const std::array<int, 3>& c) const {
    return (std::size_t(c[2]) * std::size_t(dims_[1]) + std::size_t(c[1])) * std::size_t(dims_[0]) +
           std::size_t(c[0]);
  }

  /// Whether a fluid particle or a dummy particle moved more than half the skin since the candidates were
  /// listed (the sum of the two largest moves: a pair cannot have closed by more than that).
  bool stale(const std::vector<Vec>& x) const {
    if (!listed_ || xRef_.size() != x.size()) return true;
    double fluid = 0.0, dummy = 0.0;
    const std::ptrdiff_t n = std::ptrdiff_t(x.size()), nw = std::ptrdiff_t(xw_.size());
#pragma omp parallel for schedule(static) reduction(max : fluid)
    for (std::ptrdiff_t a = 0; a < n; ++a)
      fluid = std::max(
          fluid, domain_.minimumImage<double>(Vec3(x[a].template cast<double>() - xRef_[a])).squaredNorm());
    for (std::ptrdiff_t w = 0; w < nw; ++w)
      dummy = std::max(dummy, domain_.minimumImage<double>(Vec3(xw_[w] - xwRef_[w])).squaredNorm());
    return std::sqrt(fluid) + std::sqrt(dummy) > 0.5 * skin_;
  }

  /// The candidate pairs, the dummy particles within the cutoff plus the skin of each fluid particle, through
  /// a cell grid of the dummy particles of width ≥ that reach; along an open axis the grid spans the domain
  /// and the dummy particles beyond it (the walls outside the fluid's box), so that they spread over their
  /// cells.
  void listCandidates(const std::vector<Vec>& x) {
    const double reach = cutoff_ + skin_;
    for (int k = 0; k < 3; ++k) {
      double lo = domain_.lo[k], hi = domain_.hi[k];
      if (!domain_.periodic[k])
        for (const Vec3& p : xw_) {
          lo = std::min(lo, p[k]);
          hi = std::max(hi, p[k]);
        }
      gridLo_[k] = lo;
      dims_[k] = std::max(1, static_cast<int>(std::floor((hi - lo) / reach)));
      width_[k] = (hi - lo) / dims_[k];
      if (!(width_[k] > 0.0)) width_[k] = reach;
      // The neighbour cells along the axis: −1, 0, +1, wrapped on a periodic axis (each cell once when the
      // axis has fewer than three), cut at the ends of an open one.
      offsets_[k] = dims_[k] >= 3 ? 3 : dims_[k];
    }
    const std::size_t cells = std::size_t(dims_[0]) * std::size_t(dims_[1]) * std::size_t(dims_[2]);
    cellStart_.assign(cells + 1, 0);
    const std::size_t nw = xw_.size();
    wCell_.resize(nw);
    for (std::size_t w = 0; w < nw; ++w) {
      wCell_[w] = std::uint32_t(cellIndex(cellOf(xw_[w])));
      ++cellStart_[wCell_[w] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
    cellItems_.resize(nw);
    fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t w = 0; w < nw; ++w) cellItems_[fill_[wCell_[w]]++] = std::uint32_t(w);

    const std::size_t n = x.size();
    const double r2max = reach * reach;
    candStart_.assign(n + 1, 0);
    candW_.clear();
    xRef_.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
      const Vec3 xa = x[a].template cast<double>();
      xRef_[a] = xa;
      const std::array<int, 3> c = cellOf(xa);
      std::array<int, 3> lo;
      for (int k = 0; k < 3; ++k) lo[k] = offsets_[k] == 3 ? c[k] - 1 : 0;
      for (int oz = 0; oz < offsets_[2]; ++oz)
        for (int oy = 0; oy < offsets_[1]; ++oy)
          for (int ox = 0; ox < offsets_[0]; ++ox) {
            std::array<int, 3> cc{lo[0] + ox, lo[1] + oy, lo[2] + oz};
            bool outside = false;
            for (int k = 0; k < 3; ++k) {
              if (cc[k] >= 0 && cc[k] < dims_[k]) continue;
              if (!domain_.periodic[k]) outside = true;
              cc[k] = (cc[k] % dims_[k] + dims_[k]) % dims_[k];
            }
            if (outside) continue;
            const std::size_t cell = cellIndex(cc);
            for (std::uint32_t s = cellStart_[cell]; s < cellStart_[cell + 1]; ++s) {
              const std::uint32_t w = cellItems_[s];
              if (domain_.minimumImage<double>(Vec3(xa - xw_[w])).squaredNorm() < r2max) candW_.push_back(w);
            }
          }
      candStart_[a + 1] = std::uint32_t(candW_.size());
    }
    xwRef_ = xw_;
    listed_ = true;
    ++listBuilds_;
  }

  void findPairs(const std::vector<Vec>& x) {
    const std::size_t n = x.size();
    pairStart_.assign(n + 1, 0);
    pairA_.clear();
    pairW_.clear();
    pairD_.clear();
    inside_ = 0;
    if (xw_.empty()) return;
    if (stale(x)) listCandidates(x);
    const double c2 = cutoff_ * cutoff_;
    // Two passes over the fluid particles, each split over the threads: the pairs of each, then their places
    // in the CSR arrays (a prefix sum) and the pairs themselves, in candidate order.
    auto inRange = [&](std::size_t a, std::uint32_t w, Vec3& d) {
      d = domain_.minimumImage<double>(Vec3(x[a].template cast<double>() - xw_[w]));
      const double r2 = d.squaredNorm();
      return r2 < c2 && r2 > 0.0;
    };
    const std::ptrdiff_t na = std::ptrdiff_t(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t a = 0; a < na; ++a) {
      std::uint32_t count = 0;
      Vec3 d;
      for (std::uint32_t t = candStart_[a]; t < candStart_[a + 1]; ++t)
        count += inRange(std::size_t(a), candW_[t], d);
      pairStart_[std::size_t(a) + 1] = count;
    }
    for (std::size_t a = 0; a < n; ++a) pairStart_[a + 1] += pairStart_[a];
    pairA_.resize(pairStart_[n]);
    pairW_.resize(pairStart_[n]);
    pairD_.resize(pairStart_[n]);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t a = 0; a < na; ++a) {
      std::uint32_t k = pairStart_[a];
      Vec3 d;
      for (std::uint32_t t = candStart_[a]; t < candStart_[a + 1]; ++t) {
        const std::uint32_t w = candW_[t];
        if (!inRange(std::size_t(a), w, d)) continue;
        pairA_[k] = std::uint32_t(a);
        pairW_[k] = w;
        pairD_[k] = d;
        ++k;
      }
    }
    // The same pairs by dummy particle (counting sort: within a dummy particle, by fluid particle).
    const std::size_t nw = xw_.size();
    byWStart_.assign(nw + 1, 0);
    for (std::uint32_t w : pairW_) ++byWStart_[w + 1];
    for (std::size_t w = 0; w < nw; ++w) byWStart_[w + 1] += byWStart_[w];
    byW_.resize(pairW_.size());
    fill_.assign(byWStart_.begin(), byWStart_.end() - 1);
    for (std::size_t k = 0; k < pairW_.size(); ++k) byW_[fill_[pairW_[k]]++] = std::uint32_t(k);
  }

  /// Adami Eqs. 22–28 for every dummy particle with a fluid neighbour.
  void dummyState(const sph::FluidState<Real>& state, const std::vector<Vec>& vel) {
    const double h = fluid_.h;
    // The floor of a dummy pressure: the EOS has no density at −B and below (Tait); a dummy particle under
    // such tension is outside the watchdog's density band anyway (run/watchdog.hpp), so the floor, −0.9 B,
    // never acts in a run that goes on.
    const double pFloor = -0.9 * eos_.B;
    const std::ptrdiff_t nw = std::ptrdiff_t(xw_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = 0; w < nw; ++w) {
      kernels::DummySums s;
      for (std::uint32_t t = byWStart_[w]; t < byWStart_[w + 1]; ++t) {
        const std::uint32_t k = byW_[t];
        const std::uint32_t a = pairA_[k];
        const Vec3& d = pairD_[k];  // x_a − x_w
        const double W = kernels::kernelW<Kernel>(d.norm(), h);
        s.add(W, double(state.p[a]), double(state.rho[a]), -d, vel[a].template cast<double>());
      }
      dry_[w] = !(s.w > 0.0);
      if (dry_[w]) continue;
      pW_[w] = std::max(kernels::dummyPressure(s, g_, aWall_[w]), pFloor);
      rhoW_[w] = Eos::density(eos_, pW_[w]);
      vNoSlip_[w] = kernels::dummyNoSlipVelocity(s, vWall_[w], omegaOf_[bodyOf_[w]]);
    }
  }

  /// The dummy particles' terms on the fluid; the pair accelerations are kept for the reactions.
  void fluidTerms(sph::FluidState<Real>& state, const std::vector<Vec>& vel) {
    const double h = fluid_.h;
    const kernels::MorrisViscosity::Params visc{fluid_.eta};
    const std::size_t n = state.size();
    pairAcc_.resize(pairA_.size());
    const std::ptrdiff_t na = std::ptrdiff_t(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t a = 0; a < na; ++a) {
      if (pairStart_[a] == pairStart_[a + 1]) continue;
      const double pa = double(state.p[a]), rhoA = double(state.rho[a]);
      const Vec3 va = vel[a].template cast<double>();
      Vec3 acc = Vec3::Zero();
      double drho = 0.0;
      for (std::uint32_t k = pairStart_[a]; k < pairStart_[a + 1]; ++k) {
        const std::uint32_t w = pairW_[k];
        const Vec3& d = pairD_[k];
        const double r = d.norm();
        const double dWdr = kernels::kernelDWdr<Kernel>(r, h);
        const Vec3 gradW = (dWdr / r) * d;
        const double mw = rhoW_[w] * volume_[w];
        const Vec3 aP = kernels::pressureAcceleration(mw, pa, rhoA, pW_[w], rhoW_[w], gradW);
        const kernels::MorrisViscosity::Pair<double> pv{mw, rhoA, rhoW_[w], d,  Vec3(va - vNoSlip_[w]),
                                                        r,  dWdr, h,        0.0};
        const Vec3 ak = aP + kernels::MorrisViscosity::acceleration(visc, pv);
        pairAcc_[k] = ak;
        acc += ak;
        drho += mw * (va - vWall_[w]).dot(gradW);
      }
      state.a[a] += acc.template cast<Real>();
      state.drho[a] += Real(drho);
    }
  }

  void reactions(std::span<const dem::DemBody> bodies) {
    const double m = fluid_.mass;
    const std::ptrdiff_t nw = std::ptrdiff_t(xw_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = 0; w < nw; ++w) {
      Vec3 f = Vec3::Zero();
      for (std::uint32_t t = byWStart_[w]; t < byWStart_[w + 1]; ++t) f -= pairAcc_[byW_[t]];
      fw_[w] = m * f;
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      Vec3 F = Vec3::Zero(), T = Vec3::Zero();
      bool wet = false;
      for (std::uint32_t w = firstOf_[i]; w < firstOf_[i + 1]; ++w) {
        F += fw_[w];
        T += lever_[w].cross(fw_[w]);
        wet = wet || !dry_[w];
      }
      if (wet && torqueModel_ == kernels::CouplingTorque::SymmetricStress)
        T += kernels::symmetricStressTorque(fluid_.eta, bodies[i].local.volume(), bodies[i].body.omega());
      force_[i] = F;
      torque_[i] = T;
      wetted_[i] = wet;
    }
    countInside(bodies);
  }

  /// Fluid particles with a dummy neighbour that lie inside that neighbour's body (by its planes, minimum
  /// image about the body's centroid).
  void countInside(std::span<const dem::DemBody> bodies) {
    inside_ = 0;
    const std::size_t n = pairStart_.size() - 1;
    std::size_t inside = 0;
    const std::ptrdiff_t na = std::ptrdiff_t(n);
#pragma omp parallel for schedule(static) reduction(+ : inside)
    for (std::ptrdiff_t a = 0; a < na; ++a) {
      std::uint32_t last = std::numeric_limits<std::uint32_t>::max();
      for (std::uint32_t k = pairStart_[a]; k < pairStart_[a + 1]; ++k) {
        const std::uint32_t bi = bodyOf_[pairW_[k]];
        if (bi == last) continue;
        last = bi;
        // x_a relative to the centroid: the pair's separation plus the dummy particle's lever.
        const Vec3 rel = pairD_[k] + lever_[pairW_[k]];
        const dem::RigidBody& b = bodies[bi].body;
        const Vec3 local = b.q.conjugate() * rel;  // body frame
        bool in = true;
        for (const geometry::Face& f : bodies[bi].local.faces())
          if (f.plane.signedDistance(local) >= 0.0) {
            in = false;
            break;
          }
        if (in) {
          ++inside;
          break;
        }
      }
    }
    inside_ = inside;
  }

  kernels::WallFluid fluid_;
  kernels::CouplingTorque torqueModel_;
  typename Eos::Params eos_;
  Vec3 g_;
  sph::Domain domain_;
  double cutoff_;
  // The dummy particles, body by body: body-frame positions, volumes, bodies.
  std::vector<Vec3> local_;
  std::vector<double> volume_;
  std::vector<std::uint32_t> bodyOf_, firstOf_;
  // Their state in the last apply.
  std::vector<Vec3> xw_, lever_, vWall_, aWall_, vNoSlip_, fw_;
  std::vector<double> pW_, rhoW_;
  std::vector<char> dry_;
  // Grid of the dummy particles and the candidate pairs (CSR by fluid particle), with the positions they were
  // listed at.
  double skin_;
  std::array<double, 3> gridLo_{0, 0, 0};
  std::array<int, 3> dims_{1, 1, 1}, offsets_{1, 1, 1};
  std::array<double, 3> width_{1, 1, 1};
  std::vector<std::uint32_t> cellStart_, cellItems_, wCell_, fill_, candStart_, candW_;
  std::vector<Vec3> xRef_, xwRef_;
  bool listed_ = false;
  std::size_t listBuilds_ = 0;
  // Pairs: by fluid particle (CSR pairStart_), and their order by dummy particle (byW_, CSR byWStart_).
  std::vector<std::uint32_t> pairStart_, pairA_, pairW_, byWStart_, byW_;
  std::vector<Vec3> pairD_, pairAcc_;
  // Reactions.
  std::vector<Vec3> force_, torque_, omegaOf_;
  std::vector<char> wetted_;
  std::size_t inside_ = 0;
};

}  // namespace demsph::coupling
