// The SPH–polyhedron coupling loop (Nassauer, Liedke & Kuna 2016, §4; doi 10.1007/s40571-015-0097-9),
// written once for every wall coupling (kernels/coupling) and smoothing kernel:
//
//   broad phase   the bodies in a grid over the domain (BodyGrid): a cell lists every body image (periodic
//                 images along periodic axes) whose bounding sphere + q_s h can reach a point of the cell,
//                 each with a lower bound of the distance from the cell to its surface, sorted by it. The
//                 grid is built with a skin and rebuilt only when a body has moved more than half of it, so
//                 fixed bodies cost nothing after the first step;
//   contact       per particle: the bodies of its cell in that order, until the bound exceeds q_s h; a body
//                 whose bound, centre distance − bounding radius, or largest face-plane distance (each a
//                 lower bound of its surface distance) is already no closer than the assembly's best so far,
//                 or beyond q_s h, is passed over; else geometry::closestPoint on the body's world shape.
//                 Bodies are grouped in assemblies (a tiled wall, cases::TileDef): a particle gets one
//                 contact per assembly, the closest point over its members (on a tie, the one met first); a
//                 free grain is an assembly of one;
//   law           WallCoupling::acceleration on the WallContact (distance clamped at kMinDistanceOverL · l,
//                 normal from the surface to the particle, velocity relative to the surface point v + ω × r),
//                 the assemblies in order;
//   reaction      −m a on the body at the surface point: a force and a torque about its centroid, summed
//                 per body and handed to the DEM by addReactions (after the DEM's own force evaluation);
//                 with CouplingTorque::SymmetricStress, plus −2 η V ω on each body with a contact
//                 (kernels/coupling/coupling_torque.hpp: the part of the Newtonian traction they miss).
//
// Threads: the particles are taken in blocks of kBlock, a block by one thread; each particle writes only its
// own acceleration, and the reactions are kept per block and summed in particle order afterwards, so the
// result is the same bit for bit on any number of threads.
//
// A particle on or inside a body (signed distance <= 1e-12 l) gets the largest repulsion (δ = δ_min) along
// the outward normal of the face it is nearest to (on an edge or a vertex: away from the centroid): it is
// pushed out, never given a NaN; such particles are counted (insideCount).
//
// Called from FluidSolver::step through its `external` hook: positions at t + dt, velocities v_est, the
// bodies at t + dt (the DEM drifted first).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "coupling/dem_side.hpp"
#include "coupling/wall_power.hpp"
#include "geometry/closest_point.hpp"
#include "kernels/coupling/coupling_torque.hpp"
#include "kernels/coupling/virtual_particle.hpp"
#include "sph/domain.hpp"
#include "sph/fluid_state.hpp"

namespace demsph::coupling {

/// Which bodies of a group can reach a point (see the header comment): a uniform grid over the domain
/// (clamped at the faces of non-periodic axes), each cell with the body images whose bounding sphere, grown
/// by `reach` and by half the skin, meets it. Entries in assembly order, each assembly's sorted by its bound:
/// the distance from the cell to the image's centre less the radius and half the skin, a lower bound of the
/// body's surface distance from any point of the cell while the body is within half the skin of where it was
/// at the build, shifted by the group's displacement since (displacement()). A group that moves rigidly (a
/// prescribed plate of tiles) is never rebuilt: it is queried at x − displacement.
class BodyGrid {
 public:
  static constexpr std::uint32_t kCodeBits = 25;  ///< entry = body | image code << kCodeBits
  static constexpr std::uint32_t kBodyMask = (std::uint32_t(1) << kCodeBits) - 1;
  static constexpr int kImages = 125;  ///< image codes: shifts n · L with n_k ∈ {−2, …, 2}

  struct Entry {
    double bound;            ///< [m]
    std::uint32_t body;      ///< body | code << kCodeBits, code (n_x + 2) + 5 (n_y + 2) + 25 (n_z + 2)
    std::uint32_t assembly;  ///< the body's assembly
  };

  /// Cells of edge >= `width` [m] over `domain`; bodies reach `reach` [m] beyond their bounding sphere; they
  /// may move `skin`/2 [m] (relative to the group's displacement) before the grid is rebuilt.
  BodyGrid(const sph::Domain& domain, double width, double reach, double skin)
      : domain_(domain), reach_(reach), skin_(skin) {
    for (int k = 0; k < 3; ++k) {
      const double len = domain.hi[k] - domain.lo[k];
      dims_[k] = std::clamp(static_cast<int>(std::floor(len / width)), 1, 1 << 10);
      width_[k] = len / dims_[k];
    }
    for (int code = 0; code < kImages; ++code) {
      const int n[3] = {code % 5 - 2, (code / 5) % 5 - 2, code / 25 - 2};
      for (int k = 0; k < 3; ++k)
        shift_[code][k] = domain.periodic[k] ? n[k] * (domain.hi[k] - domain.lo[k]) : 0.0;
    }
  }

  /// The group's displacement since the build (its first member's) and, per member, the periodic lattice
  /// vector `offset[b]` that brings its centre back to where the grid expects it (nonzero once the DEM has
  /// wrapped it across a periodic face) [m]; true if the grid does not hold the members: never built, or one
  /// of them moved more than half the skin relative to the displacement.
  bool stale(std::span<const Vec3> centres, std::span<const std::uint32_t> members, std::span<Vec3> offset) {
    if (!built_) return true;
    if (members.empty()) return false;
    displacement_ = centres[members[0]] - builtCentres_[0];
    const double limit2 = 0.25 * skin_ * skin_;
    for (std::size_t m = 0; m < members.size(); ++m) {
      const std::uint32_t b = members[m];
      const Vec3 deviation = centres[b] - builtCentres_[m] - displacement_;
      const Vec3 wrapped = domain_.minimumImage<double>(deviation);
      offset[b] = wrapped - deviation;
      if (wrapped.squaredNorm() > limit2) return true;
    }
    return false;
  }

  /// Build for the members at their centres (their offsets become zero).
  void build(std::span<const Vec3> centres, std::span<const double> radii,
             std::span<const std::uint32_t> assemblyOf, std::span<const std::uint32_t> members,
             std::span<Vec3> offset) {
    if (centres.size() > kBodyMask) throw std::length_error("BodyGrid: more than 2^25 - 1 bodies");
    builtCentres_.clear();
    for (std::uint32_t b : members) {
      builtCentres_.push_back(centres[b]);
      offset[b] = Vec3::Zero();
    }
    displacement_ = Vec3::Zero();
    built_ = true;
    ++builds_;
    const std::size_t cells = std::size_t(dims_[0]) * dims_[1] * dims_[2];
    std::vector<std::uint64_t> keyed;  // cell << 32 | index into found
    std::vector<Entry> found;
    for (std::uint32_t b : members) {
      const double grow = radii[b] + reach_ + 0.5 * skin_;
      // Images along each axis: n = 0, and along a periodic axis every n ∈ {−2, …, 2} whose sphere meets
      // the box (a centre up to a box length outside it is still found).
      int nLo[3], nHi[3];
      for (int k = 0; k < 3; ++k) {
        nLo[k] = nHi[k] = 0;
        if (!domain_.periodic[k]) continue;
        const double len = domain_.hi[k] - domain_.lo[k];
        nLo[k] = 2;
        nHi[k] = -2;
        for (int i = -2; i <= 2; ++i)
          if (centres[b][k] + i * len + grow >= domain_.lo[k] &&
              centres[b][k] + i * len - grow < domain_.hi[k]) {
            nLo[k] = std::min(nLo[k], i);
            nHi[k] = std::max(nHi[k], i);
          }
      }
      for (int nz = nLo[2]; nz <= nHi[2]; ++nz)
        for (int ny = nLo[1]; ny <= nHi[1]; ++ny)
          for (int nx = nLo[0]; nx <= nHi[0]; ++nx) {
            const int code = (nx + 2) + 5 * (ny + 2) + 25 * (nz + 2);
            const Vec3 c = centres[b] + shift_[code];
            int first[3], last[3];
            for (int k = 0; k < 3; ++k) {
              first[k] = std::clamp(static_cast<int>(std::floor((c[k] - grow - domain_.lo[k]) / width_[k])),
                                    0, dims_[k] - 1);
              last[k] = std::clamp(static_cast<int>(std::floor((c[k] + grow - domain_.lo[k]) / width_[k])), 0,
                                   dims_[k] - 1);
            }
            for (int iz = first[2]; iz <= last[2]; ++iz)
              for (int iy = first[1]; iy <= last[1]; ++iy)
                for (int ix = first[0]; ix <= last[0]; ++ix) {
                  const int idx[3] = {ix, iy, iz};
                  const double d = distanceToCell(c, idx);
                  if (d > grow) continue;
                  const std::size_t cell = (std::size_t(iz) * dims_[1] + iy) * dims_[0] + ix;
                  keyed.push_back((std::uint64_t(cell) << 32) | found.size());
                  found.push_back(Entry{d - radii[b] - 0.5 * skin_, b | (std::uint32_t(code) << kCodeBits),
                                        assemblyOf[b]});
                }
          }
    }
    cellStart_.assign(cells + 1, 0);
    for (std::uint64_t k : keyed) ++cellStart_[(k >> 32) + 1];
    for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
    entries_.resize(keyed.size());
    std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::uint64_t k : keyed) entries_[fill[k >> 32]++] = found[k & 0xffffffffu];
    for (std::size_t c = 0; c < cells; ++c)
      std::sort(entries_.begin() + cellStart_[c], entries_.begin() + cellStart_[c + 1],
                [](const Entry& a, const Entry& b) {
                  if (a.assembly != b.assembly) return a.assembly < b.assembly;
                  return a.bound != b.bound ? a.bound < b.bound : a.body < b.body;
                });
  }

  /// The grid's frame: x less the group's displacement, wrapped into the box along the periodic axes [m].
  Vec3 toGrid(const Vec3& x) const {
    Vec3 q = x - displacement_;
    for (int k = 0; k < 3; ++k)
      if (domain_.periodic[k] && !(q[k] >= domain_.lo[k] && q[k] < domain_.hi[k])) {
        domain_.wrap<double>(q);
        break;
      }
    return q;
  }
  /// The cell holding q, a point in the grid's frame (clamped at the faces of the non-periodic axes) [-].
  std::size_t cellOf(const Vec3& q) const {
    std::size_t cell = 0;
    for (int k = 2; k >= 0; --k) {
      const int i =
          std::clamp(static_cast<int>(std::floor((q[k] - domain_.lo[k]) / width_[k])), 0, dims_[k] - 1);
      cell = cell * std::size_t(dims_[k]) + std::size_t(i);
    }
    return cell;
  }
  const Entry* begin(std::size_t cell) const { return entries_.data() + cellStart_[cell]; }
  const Entry* end(std::size_t cell) const { return entries_.data() + cellStart_[cell + 1]; }
  /// The image shift of an entry's code [m].
  const Vec3& shift(std::uint32_t entry) const { return shift_[entry >> kCodeBits]; }
  const Vec3& displacement() const { return displacement_; }
  std::size_t builds() const { return builds_; }
  std::size_t entryCount() const { return entries_.size(); }

 private:
  /// Distance from c to cell idx (its faces on a non-periodic axis's ends pushed to infinity: particles that
  /// left the box are clamped into it) [m].
  double distanceToCell(const Vec3& c, const int idx[3]) const {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      double lo = domain_.lo[k] + idx[k] * width_[k], hi = lo + width_[k];
      if (!domain_.periodic[k]) {
        if (idx[k] == 0) lo = -INFINITY;
        if (idx[k] == dims_[k] - 1) hi = INFINITY;
      }
      const double g = c[k] < lo ? lo - c[k] : c[k] > hi ? c[k] - hi : 0.0;
      d2 += g * g;
    }
    return std::sqrt(d2);
  }

  sph::Domain domain_;
  double reach_, skin_;
  std::array<int, 3> dims_{1, 1, 1};
  std::array<double, 3> width_{1, 1, 1};
  std::array<Vec3, kImages> shift_{};
  std::vector<std::uint32_t> cellStart_;
  std::vector<Entry> entries_;
  std::vector<Vec3> builtCentres_;  ///< per member, at the build [m]
  Vec3 displacement_ = Vec3::Zero();
  bool built_ = false;
  std::size_t builds_ = 0;
};

template <kernels::SmoothingKernel Kernel, class Wall, class Real>
class FluidBodyCoupling {
 public:
  using Vec = sph::Vec3T<Real>;
  /// Particles per block of the parallel loop [-].
  static constexpr std::size_t kBlock = 512;
  /// The body grids' cell width [× the support q_s h]; the skin of the free bodies' grid [× h] and of the
  /// grids of bodies that do not move or move rigidly (it only absorbs the rounding of their drift) [× h].
  static constexpr double kCellOverCutoff = 1.0 / 3.0, kFreeSkinOverH = 0.5, kRigidSkinOverH = 1e-3;

  /// `assemblyOf[i]`: the assembly of body i (consecutive integers from 0); `torque`: model.coupling_torque.
  FluidBodyCoupling(const kernels::WallFluid& fluid, const sph::Domain& domain,
                    std::vector<std::uint32_t> assemblyOf, kernels::CouplingTorque torque)
      : fluid_(fluid),
        torqueModel_(torque),
        params_(Wall::template make<Kernel>(fluid)),
        domain_(domain),
        cutoff_(Kernel::support * fluid.h),
        minDistance_(kernels::kMinDistanceOverL * fluid.spacing),
        assemblyOf_(std::move(assemblyOf)) {
    force_.assign(assemblyOf_.size(), Vec3::Zero());
    torque_.assign(assemblyOf_.size(), Vec3::Zero());
  }

  /// Add the wall accelerations to state.a; record the reactions on the bodies.
  void apply(const DemSide& dem, sph::FluidState<Real>& state, const std::vector<Vec>& vel) {
    const auto bodies = dem.bodies();
    const std::size_t nb = bodies.size();
    std::fill(force_.begin(), force_.end(), Vec3::Zero());
    std::fill(torque_.begin(), torque_.end(), Vec3::Zero());
    wetted_.assign(nb, 0);
    contacts_ = 0;
    inside_ = 0;
    centre_.resize(nb);
    radius_.resize(nb);
    shape_.resize(nb);
    for (std::size_t i = 0; i < nb; ++i) {
      centre_[i] = bodies[i].body.x;
      radius_[i] = bodies[i].local.boundingRadius();
      shape_[i] = &dem.worldShape(i);
    }
    offset_.resize(nb);
    if (groupedBodies_ != nb) makeGroups(bodies);
    for (Group& g : groups_)
      if (g.grid.stale(centre_, g.members, offset_))
        g.grid.build(centre_, radius_, assemblyOf_, g.members, offset_);
    // What the search and the law read of a body, in one record.
    ref_.resize(nb);
    for (std::size_t i = 0; i < nb; ++i)
      ref_[i] =
          BodyRef{Vec3(centre_[i] + offset_[i]), offset_[i], radius_[i], shape_[i], bodies[i].body.omega()};

    const std::size_t n = state.size();
    const std::size_t blocks = (n + kBlock - 1) / kBlock;
    if (blocks_.size() < blocks) blocks_.resize(blocks);
    const double m = double(state.mass);
    const std::ptrdiff_t blockCount = std::ptrdiff_t(blocks);
#pragma omp parallel
    {
      std::vector<Best> best;  // this particle's contact per assembly
      best.reserve(8);
#pragma omp for schedule(dynamic, 1)
      for (std::ptrdiff_t k = 0; k < blockCount; ++k) {
        Block& block = blocks_[std::size_t(k)];
        block.reactions.clear();
        block.inside = 0;
        const std::size_t p1 = std::min(n, std::size_t(k + 1) * kBlock);
        for (std::size_t p = std::size_t(k) * kBlock; p < p1; ++p) {
          search(state.x[p].template cast<double>(), best);
          for (const Best& b : best) contact(b, p, m, bodies, state, vel, block);
        }
      }
    }
    for (std::size_t k = 0; k < blocks; ++k) {
      for (const Reaction& r : blocks_[k].reactions) {
        force_[r.body] += r.force;
        torque_[r.body] += r.torque;
        wetted_[r.body] = 1;
      }
      contacts_ += blocks_[k].reactions.size();
      inside_ += blocks_[k].inside;
    }
    if (torqueModel_ == kernels::CouplingTorque::SymmetricStress)
      for (std::size_t i = 0; i < nb; ++i)
        if (wetted_[i])
          torque_[i] +=
              kernels::symmetricStressTorque(fluid_.eta, bodies[i].local.volume(), bodies[i].body.omega());
  }

  /// Hand the reactions of the last apply to the DEM (after its computeForces).
  void addReactions(DemSide& dem) const {
    for (std::size_t i = 0; i < force_.size(); ++i) dem.addLoad(i, force_[i], torque_[i]);
  }

  /// Fluid force [N] and torque about the centroid [N m] on body i in the last apply.
  const Vec3& fluidForce(std::size_t i) const {
    return force_[i];
  }
  const Vec3& fluidTorque(std::size_t i) const {
    return torque_[i];
  }
  /// Particle–assembly contacts of the last apply [-].
  std::size_t contactCount() const {
    return contacts_;
  }
  /// Particles on or inside a solid in the last apply (one per particle and assembly) [-].
  std::size_t insideCount() const {
    return inside_;
  }
  double cutoff() const {
    return cutoff_;
  }
  /// Builds of the body grids so far (one per grid for bodies that do not move or move rigidly) [-].
  std::size_t gridBuilds() const {
    std::size_t n = 0;
    for (const Group& g : groups_) n += g.grid.builds();
    return n;
  }

  /// The wall law's powers (wall_power.hpp) [W] at the fluid's and the bodies' present positions and
  /// velocities (the bodies where the last apply had them): each particle's contacts found again as apply
  /// finds them, the law evaluated twice, as it is and at zero relative velocity (its repulsion alone); the
  /// difference is the viscous part. A pass apart from apply; serial.
  WallPower wallPower(const DemSide& dem, const sph::FluidState<Real>& state) const {
    const auto bodies = dem.bodies();
    const double m = double(state.mass);
    WallPower power;
    if (groupedBodies_ != bodies.size()) return power;  // no apply yet
    std::vector<Best> best;
    for (std::size_t p = 0; p < state.size(); ++p) {
      search(state.x[p].template cast<double>(), best);
      for (const Best& b : best) {
        const dem::RigidBody& body = bodies[b.body].body;
        // The normal as contact() takes it.
        Vec3 normal;
        const Vec3 toParticle = b.particle - b.point;
        if (b.signedDistance > 1e-12 * fluid_.spacing) {
          normal = toParticle / b.signedDistance;
        } else {
          const double len = toParticle.norm();
          if (len > 1e-12 * fluid_.spacing)
            normal = -toParticle / len;
          else if (b.faceNormal.squaredNorm() > 0.0)
            normal = b.faceNormal;
          else {
            const Vec3 r = b.particle - body.x;
            normal = r.norm() > 0.0 ? Vec3(r.normalized()) : Vec3::UnitY();
          }
        }
        const Vec3 vSurface = body.v + body.omega().cross(Vec3(b.point - body.x));
        kernels::WallContact c;
        c.distance = std::max(b.signedDistance, minDistance_);
        c.normal = normal;
        c.relativeVelocity = state.v[p].template cast<double>() - vSurface;
        c.density = double(state.rho[p]);
        const Vec3 a = Wall::template acceleration<Kernel>(params_, c);
        kernels::WallContact still = c;
        still.relativeVelocity = Vec3::Zero();
        const Vec3 aStill = Wall::template acceleration<Kernel>(params_, still);
        power.viscous -= m * (a - aStill).dot(c.relativeVelocity);
        power.other -= m * aStill.dot(c.relativeVelocity);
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
  struct Best {
    std::uint32_t assembly = 0;
    std::uint32_t body = 0;
    double signedDistance = 0.0;
    Vec3 point = Vec3::Zero();       ///< surface point, in the frame of the body's world shape [m]
    Vec3 particle = Vec3::Zero();    ///< the particle's image next to the body [m]
    Vec3 faceNormal = Vec3::Zero();  ///< outward unit normal of the face the point lies on (0: edge, vertex)
  };
  struct Reaction {
    std::uint32_t body;
    Vec3 force, torque;  ///< on the body [N], about its centroid [N m]
  };
  struct Block {
    std::vector<Reaction> reactions;  ///< in particle order
    std::size_t inside = 0;
  };

  /// Bodies searched together, with their grid: those that are fixed; each prescribed assembly (its bodies
  /// share one translation); the free bodies.
  struct Group {
    std::vector<std::uint32_t> members;
    BodyGrid grid;
  };

  void makeGroups(std::span<const dem::DemBody> bodies) {
    const double h = fluid_.h;
    groups_.clear();
    groupedBodies_ = bodies.size();
    auto add = [&](double skin) -> Group& {
      groups_.push_back(Group{{}, BodyGrid(domain_, kCellOverCutoff * cutoff_, cutoff_, skin)});
      return groups_.back();
    };
    std::vector<std::uint32_t> fixed, free;
    std::vector<std::vector<std::uint32_t>> prescribed;
    for (std::uint32_t i = 0; i < bodies.size(); ++i) {
      switch (bodies[i].body.motion) {
        case dem::Motion::Fixed:
          fixed.push_back(i);
          break;
        case dem::Motion::Free:
          free.push_back(i);
          break;
        case dem::Motion::Prescribed:
          if (prescribed.size() <= assemblyOf_[i]) prescribed.resize(assemblyOf_[i] + 1);
          prescribed[assemblyOf_[i]].push_back(i);
          break;
      }
    }
    if (!fixed.empty()) add(kRigidSkinOverH * h).members = std::move(fixed);
    for (std::vector<std::uint32_t>& p : prescribed)
      if (!p.empty()) add(kRigidSkinOverH * h).members = std::move(p);
    if (!free.empty()) add(kFreeSkinOverH * h).members = std::move(free);
  }

  /// The closest point of each assembly within the support of a particle at x (see the header comment), in
  /// assembly order.
  void search(const Vec3& x, std::vector<Best>& best) const {
    best.clear();
    for (const Group& g : groups_) {
      const Vec3 q = g.grid.toGrid(x);
      const Vec3 xg = q + g.grid.displacement();  // the particle's image the grid's entries refer to
      const std::size_t cell = g.grid.cellOf(q);
      const BodyGrid::Entry* e = g.grid.begin(cell);
      const BodyGrid::Entry* const end = g.grid.end(cell);
      while (e != end) {
        const std::uint32_t assembly = e->assembly;
        Best found;
        bool seen = false;
        for (; e != end && e->assembly == assembly; ++e) {
          // The rest of the assembly's bodies are no closer than this bound.
          if (seen && e->bound >= found.signedDistance) {
            while (e != end && e->assembly == assembly) ++e;
            break;
          }
          const std::uint32_t bi = e->body & BodyGrid::kBodyMask;
          const BodyRef& ref = ref_[bi];
          const Vec3& image = g.grid.shift(e->body);
          const Vec3 d = (xg - image) - ref.gridCentre;
          const double radius = ref.radius;
          const double reach = radius + cutoff_;
          const double d2 = d.squaredNorm();
          if (d2 > reach * reach) continue;
          // This body cannot be closer: |d| − radius >= the best so far (squared: best + radius >= 0, as a
          // point inside is at most its bounding radius deep).
          const double limit = found.signedDistance + radius;
          if (seen && d2 >= limit * limit) continue;
          const Vec3 xp = (xg - image) - ref.offset;  // the particle's image next to the body
          const geometry::ConvexPolyhedron& shape = *ref.shape;
          double planes =
              -INFINITY;  // the largest face-plane distance: a lower bound of the surface distance
          for (const geometry::Face& f : shape.faces()) planes = std::max(planes, f.plane.signedDistance(xp));
          if (planes > cutoff_ || (seen && planes >= found.signedDistance)) continue;
          const geometry::SurfacePoint sp = geometry::closestPoint(shape, xp);
          if (sp.signedDistance > cutoff_) continue;
          if (seen && sp.signedDistance >= found.signedDistance) continue;
          const Vec3 faceNormal = sp.feature == geometry::Feature::Face && sp.index >= 0
                                      ? Vec3(shape.faces()[std::size_t(sp.index)].plane.normal)
                                      : Vec3::Zero();
          found = Best{assembly, bi, sp.signedDistance, sp.point, xp, faceNormal};
          seen = true;
        }
        if (seen) best.push_back(found);
      }
    }
    // Assemblies in order across the groups (each group's come in order).
    if (groups_.size() > 1)
      std::sort(best.begin(), best.end(),
                [](const Best& a, const Best& b) { return a.assembly < b.assembly; });
  }

  /// The wall law on particle p for its contact b; the reaction into the block.
  void contact(const Best& b, std::size_t p, double m, std::span<const dem::DemBody> bodies,
               sph::FluidState<Real>& state, const std::vector<Vec>& vel, Block& block) const {
    const dem::RigidBody& body = bodies[b.body].body;
    Vec3 normal;
    const Vec3 toParticle = b.particle - b.point;
    if (b.signedDistance > 1e-12 * fluid_.spacing) {
      normal = toParticle / b.signedDistance;
    } else {
      ++block.inside;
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
    const Vec3 vSurface = body.v + ref_[b.body].omega.cross(lever);
    kernels::WallContact c;
    c.distance = std::max(b.signedDistance, minDistance_);
    c.normal = normal;
    c.relativeVelocity = vel[p].template cast<double>() - vSurface;
    c.density = double(state.rho[p]);
    const Vec3 a = Wall::template acceleration<Kernel>(params_, c);
    state.a[p] += a.cast<Real>();
    const Vec3 onBody = -m * a;
    block.reactions.push_back(Reaction{b.body, onBody, lever.cross(onBody)});
  }

  kernels::WallFluid fluid_;
  kernels::CouplingTorque torqueModel_;
  typename Wall::template Params<Kernel> params_;
  sph::Domain domain_;
  double cutoff_, minDistance_;
  std::vector<std::uint32_t> assemblyOf_;  ///< per body
  std::vector<Group> groups_;              ///< made at the first apply, from the bodies' motions then
  std::size_t groupedBodies_ = 0;
  std::vector<Vec3> force_, torque_;  ///< per body
  std::size_t contacts_ = 0, inside_ = 0;
  // Per body, for the last apply: centroid [m], bounding radius [m], world shape.
  std::vector<Vec3> centre_, offset_;  ///< offset: BodyGrid::stale
  std::vector<double> radius_;
  std::vector<const geometry::ConvexPolyhedron*> shape_;
  struct BodyRef {
    Vec3 gridCentre;  ///< centre + offset: where the body's grid expects it [m]
    Vec3 offset;      ///< BodyGrid::stale [m]
    double radius;    ///< bounding radius [m]
    const geometry::ConvexPolyhedron* shape;
    Vec3 omega;  ///< world angular velocity [rad/s]
  };
  std::vector<BodyRef> ref_;
  std::vector<char> wetted_;  ///< per body: a contact in the last apply
  std::vector<Block> blocks_;
};

}  // namespace demsph::coupling
