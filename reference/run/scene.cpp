#include "run/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "cases/case_checks.hpp"
#include "cases/case_reader.hpp"
#include "coupling/fluid_packing.hpp"
#include "geometry/closest_point.hpp"
#include "geometry/shell_particles.hpp"
#include "io/number_format.hpp"

namespace demsph::run {

using cases::CaseError;

std::vector<Eigen::Vector3d> latticePositions(const cases::BoxRegion& region, double l,
                                              std::array<std::size_t, 3>& layers) {
  for (int k = 0; k < 3; ++k) {
    // Layers whose cell [lo + i l, lo + (i+1) l] fits the region; 1e-6 l absorbs decimal round-off.
    layers[k] = static_cast<std::size_t>(std::floor((region.hi[k] - region.lo[k]) / l + 1e-6));
  }
  std::vector<Eigen::Vector3d> x;
  x.reserve(layers[0] * layers[1] * layers[2]);
  for (std::size_t iz = 0; iz < layers[2]; ++iz)
    for (std::size_t iy = 0; iy < layers[1]; ++iy)
      for (std::size_t ix = 0; ix < layers[0]; ++ix) {
        x.emplace_back(region.lo[0] + (double(ix) + 0.5) * l, region.lo[1] + (double(iy) + 0.5) * l,
                       region.lo[2] + (double(iz) + 0.5) * l);
      }
  return x;
}

namespace {

/// A number in a message: 4 significant digits.
std::string formatNumber(double x) {
  return io::formatNumber(x, 4);
}

Eigen::Vector3d initialVelocity(const cases::InitialVelocity& iv, const Eigen::Vector3d& x,
                                const sph::Domain& domain) {
  return std::visit(
      [&]<class Kind>(const Kind& k) -> Eigen::Vector3d {
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        if constexpr (std::is_same_v<Kind, cases::UniformVelocity>) {
          v = k.value;
        } else if constexpr (std::is_same_v<Kind, cases::ShearWaveVelocity>) {
          v[k.component] =
              k.amplitude * std::sin(2.0 * std::numbers::pi * (x[k.axis] - domain.lo[k.axis]) / k.wavelength);
        } else {
          static_assert(std::is_same_v<Kind, cases::LinearShearVelocity>);
          v[k.component] = k.rate * (x[k.axis] - k.origin);
        }
        return v;
      },
      iv);
}

}  // namespace

namespace {

/// A profile monitor reports bin means: every bin must hold a particle at the start.
void checkProfileBins(const cases::CaseDef& def, const FluidScene& scene) {
  for (const cases::MonitorDef& m : def.monitors) {
    const cases::ProfileBins* profile = std::visit(
        []<class Kind>(const Kind& k) -> const cases::ProfileBins* {
          if constexpr (std::is_base_of_v<cases::ProfileBins, Kind>)
            return &k;
          else
            return nullptr;
        },
        m.kind);
    if (!profile) continue;
    const int axis = profile->axis;
    const auto [lo, width] = profile->loAndWidth(scene.domain.lo[axis], scene.domain.hi[axis]);
    std::vector<std::size_t> count(static_cast<std::size_t>(profile->bins), 0);
    for (std::size_t i = 0; i < scene.fluidCount; ++i) {  // the fluid's particles, not the walls'
      const auto& p = scene.initial.x[i];
      const long b = std::clamp(static_cast<long>(std::floor((p[axis] - lo) / width)), 0L,
                                static_cast<long>(profile->bins) - 1);
      ++count[static_cast<std::size_t>(b)];
    }
    for (std::size_t b = 0; b < count.size(); ++b) {
      if (count[b] == 0) {
        throw CaseError(def.file + ": " + m.path + "/bins: bin " + std::to_string(b) + " of " +
                        std::to_string(profile->bins) + " along " + cases::axisName(axis) +
                        " holds no particle at t = 0 (the fluid has " + std::to_string(scene.layers[axis]) +
                        " layers along " + cases::axisName(axis) + "); use fewer bins");
      }
    }
  }
}

/// The initial velocities and densities of every particle from its position: the fluid's from
/// fluid.initial_velocity and fluid.initial_density, the walls' velocities from theirs.
void setInitialFields(const cases::CaseDef& def, FluidScene& scene) {
  const cases::FluidDef& f = *def.fluid;
  const auto& x = scene.initial.x;
  for (std::size_t i = 0; i < x.size(); ++i) {
    scene.initial.v[i] = initialVelocity(f.initialVelocity, x[i], scene.domain);
    scene.initial.rho[i] = f.density;
  }
  for (std::size_t k = 0; k < f.walls.size(); ++k)
    for (std::size_t i = scene.walls[k].first; i < scene.walls[k].first + scene.walls[k].count; ++i)
      scene.initial.v[i] = f.walls[k].velocity;
  if (f.initialDensity == cases::InitialDensity::Hydrostatic) {
    // The reader checked: gravity along one axis k, not periodic. Depth below the region's upper face.
    int k = 0;
    while (def.gravity[k] == 0.0) ++k;
    const double g = std::abs(def.gravity[k]);
    std::visit(
        [&](auto tag) {
          using Eos = typename decltype(tag)::type;
          for (std::size_t i = 0; i < x.size(); ++i) {
            const double depth = def.gravity[k] < 0.0 ? f.region.hi[k] - x[i][k] : x[i][k] - f.region.lo[k];
            scene.initial.rho[i] = Eos::hydrostaticDensity(scene.params.eos, g * depth);
          }
        },
        def.model.eos);
  }
}

/// The fluid of a fluid or coupled run (the case checked by cases::checkFluidRun or checkCoupledRun).
FluidScene fluidPart(const cases::CaseDef& def) {
  const cases::FluidDef& f = *def.fluid;

  FluidScene scene;
  scene.caseName = def.name;
  scene.caseFile = def.file;
  scene.model = def.model;
  scene.fluid = f;
  scene.time = *def.time;
  scene.output = def.output;
  scene.monitors = def.monitors;

  scene.params.spacing = f.spacing;
  scene.params.hRatio = f.hRatio;
  scene.params.eos = kernels::TaitEos::Params{f.density, f.eos.B, f.eos.chi};
  scene.params.gravity = def.gravity;
  scene.domain.lo = def.domain->lo;
  scene.domain.hi = def.domain->hi;
  scene.domain.periodic = def.domain->periodic;

  std::vector<Eigen::Vector3d> x = latticePositions(f.region, f.spacing, scene.layers);
  scene.fluidCount = x.size();
  for (const cases::FluidWallDef& w : f.walls) {
    std::array<std::size_t, 3> wallLayers{};
    const std::vector<Eigen::Vector3d> xw = latticePositions(w.region, f.spacing, wallLayers);
    scene.walls.push_back(FluidWallRange{w.name, x.size(), xw.size()});
    x.insert(x.end(), xw.begin(), xw.end());
  }
  scene.initial.x = x;
  scene.initial.resize(x.size());
  setInitialFields(def, scene);
  scene.initial.mass = scene.params.mass();

  return scene;
}

}  // namespace

FluidScene buildFluidScene(const cases::CaseDef& def) {
  cases::checkFluidRun(def);
  FluidScene scene = fluidPart(def);
  checkProfileBins(def, scene);
  return scene;
}

std::vector<std::uint32_t> DemScene::groupOf() const {
  std::vector<std::uint32_t> of(bodies.size(), 0);
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t b : groups[g].members) of[b] = std::uint32_t(g);
  return of;
}

namespace {

/// The bodies (tiles expanded), the periodic-length check and the impact speed: what DEM-only and coupled
/// runs share (the case checked by cases::checkDemRun or checkCoupledRun).
DemScene demPart(const cases::CaseDef& def) {
  DemScene scene;
  scene.caseName = def.name;
  scene.caseFile = def.file;
  scene.model = def.model;
  scene.time = *def.time;
  scene.output = def.output;
  scene.monitors = def.monitors;
  scene.params.gravity = def.gravity;
  scene.params.frictionRegularization = def.dem.frictionRegularization;
  if (def.domain) {
    scene.params.box = dem::PeriodicBox{def.domain->lo, def.domain->hi, def.domain->periodic};
  }

  cases::ShapeCache shapes;
  for (std::size_t i = 0; i < def.bodies.size(); ++i) {
    const cases::BodyDef& d = def.bodies[i];
    const std::string at = def.file + ": /bodies/" + std::to_string(i);
    const geometry::ConvexPolyhedron& shape = shapes.build(d.shape, d.name);
    const std::optional<double> sphereRadius = cases::sphereRadius(d.shape);
    dem::DemBody b;
    b.name = d.name;
    b.material = *d.material;
    try {
      if (sphereRadius) {  // a true sphere: its own mass properties; `shape` (centred) is its picture
        b.body = dem::makeSphereBody(*sphereRadius, d.density, d.position, d.orientation);
        b.local = shape;
        b.sphereRadius = *sphereRadius;
      } else {
        b.body = dem::makeRigidBody(shape, d.density, geometry::Pose{d.position, d.orientation}, &b.local);
      }
    } catch (const std::invalid_argument& e) {
      throw CaseError(at + ": body \"" + d.name + "\": " + e.what());
    }
    b.body.x = scene.params.box.wrap(b.body.x);  // the same configuration, with every centroid in the box
    const cases::BodyVelocities v = cases::initialVelocities(d);
    std::visit(
        [&]<class Motion>(const Motion& m) {
          if constexpr (std::is_same_v<Motion, cases::FreeMotion>) {
            b.body.motion = dem::Motion::Free;
          } else if constexpr (std::is_same_v<Motion, cases::FixedMotion>) {
            b.body.motion = dem::Motion::Fixed;
          } else {
            b.body.motion = dem::Motion::Prescribed;
            b.body.prescribedV = m.velocity;
            b.body.prescribedOmega = m.angularVelocity;
          }
        },
        d.motion);
    b.body.v = v.velocity;
    b.body.setOmega(v.angularVelocity);
    if (!(surfaceSpeed(b) < cases::kSpeedOfLight)) {  // the reader checked |v|; |ω| r needs the shape
      throw CaseError(at +
                      (std::holds_alternative<cases::PrescribedMotion>(d.motion) ? "/motion/angular_velocity"
                                                                                 : "/angular_velocity") +
                      ": body \"" + d.name + "\": its surface speed |v| + |ω| r_bounding = " +
                      (std::isfinite(surfaceSpeed(b)) ? formatNumber(surfaceSpeed(b)) + " m/s"
                                                      : std::string("(overflows a double)")) +
                      " is not below the speed of light, 2.998e8 m/s (the solvers are Newtonian)");
    }
    BodyGroup group{d.name, {}};
    if (!d.tile) {
      group.members.push_back(scene.bodies.size());
      scene.bodies.push_back(std::move(b));
    } else {
      // The copies: the same body moved by (i px, j py, k pz), named name[i,j,k].
      const cases::TileDef& tile = *d.tile;
      for (int k = 0; k < tile.counts[2]; ++k)
        for (int j = 0; j < tile.counts[1]; ++j)
          for (int ii = 0; ii < tile.counts[0]; ++ii) {
            dem::DemBody copy = b;
            copy.name =
                d.name + "[" + std::to_string(ii) + "," + std::to_string(j) + "," + std::to_string(k) + "]";
            copy.body.x = scene.params.box.wrap(Eigen::Vector3d(
                b.body.x + Eigen::Vector3d(ii * tile.pitch[0], j * tile.pitch[1], k * tile.pitch[2])));
            group.members.push_back(scene.bodies.size());
            scene.bodies.push_back(std::move(copy));
          }
    }
    scene.groups.push_back(std::move(group));
  }

  // Minimum image: a body meets one image of each other body when every periodic length is at least the sum
  // of the two bounding diameters (broad_phase.hpp: two images of b, L apart, cannot both lie within r_a +
  // r_b of a). The broad phase is rebuilt every step, so no margin is needed (a factor 2 was asked until
  // 2026-12-22; it kept a slurry of 20 spiky grains out of a box of a few thousand fluid particles).
  if (def.domain) {
    double largest = 0.0;
    std::size_t ia = 0, ib = 0;
    auto consider = [&](std::size_t i, std::size_t j) {
      if (scene.bodies[i].body.motion != dem::Motion::Free &&
          scene.bodies[j].body.motion != dem::Motion::Free)
        return;
      const double sum = 2.0 * (scene.bodies[i].radius() + scene.bodies[j].radius());
      if (sum > largest) {
        largest = sum;
        ia = i;
        ib = j;
      }
    };
    // Pairs of two bodies first, so that a tie names two bodies; then each body with its own image.
    for (std::size_t i = 0; i < scene.bodies.size(); ++i)
      for (std::size_t j = i + 1; j < scene.bodies.size(); ++j) consider(i, j);
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) consider(i, i);
    for (int k = 0; k < 3; ++k) {
      const double length = def.domain->hi[k] - def.domain->lo[k];
      if (!def.domain->periodic[k] || length >= largest) continue;
      const std::string pair =
          ia == ib ? "body \"" + scene.bodies[ia].name + "\" and its own image"
                   : "bodies \"" + scene.bodies[ia].name + "\" and \"" + scene.bodies[ib].name + "\"";
      throw CaseError(def.file + ": /domain/box: along the periodic axis " + cases::axisName(k) +
                      " the domain is " + formatNumber(length) +
                      " m long, shorter than the largest sum of two bounding diameters (" + pair + ": " +
                      formatNumber(largest) +
                      " m) that the minimum-image contact search needs; make the box longer");
    }
  }

  // The impact speed of the automatic step.
  if (def.dem.impactSpeed) {
    scene.impactSpeed = *def.dem.impactSpeed;
    scene.impactSpeedSource = "dem.impact_speed";
  } else {
    for (const dem::DemBody& b : scene.bodies) {
      if (b.body.motion == dem::Motion::Fixed) continue;
      const double v = surfaceSpeed(b);
      if (v > scene.impactSpeed) {
        scene.impactSpeed = v;
        scene.impactSpeedSource = "body \"" + b.name + "\": |v| + |ω| r_bounding";
      }
    }
    const double g = def.gravity.norm();
    if (g > 0.0) {
      const Eigen::Vector3d down = def.gravity / g;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const dem::DemBody& b : scene.bodies) {
        const double r = b.radius(), h = down.dot(b.body.x);
        lo = std::min(lo, h - r);
        hi = std::max(hi, h + r);
      }
      const double v = std::sqrt(2.0 * g * (hi - lo));
      if (!(v < cases::kSpeedOfLight)) {
        throw CaseError(def.file + ": /gravity: the fastest fall within the scene, sqrt(2 |g| H) = " +
                        (std::isfinite(v) ? formatNumber(v) + " m/s" : std::string("(overflows a double)")) +
                        " (H = " + formatNumber(hi - lo) +
                        " m, the extent of the bodies along g), is not below the speed of "
                        "light, 2.998e8 m/s (the solvers are Newtonian)");
      }
      if (v > scene.impactSpeed) {
        scene.impactSpeed = v;
        scene.impactSpeedSource = "gravity: sqrt(2 |g| H), H = " + formatNumber(hi - lo) +
                                  " m the extent of the bounding spheres along g";
      }
    }
  }
  return scene;
}

}  // namespace

DemScene buildDemScene(const cases::CaseDef& def) {
  cases::checkDemRun(def);
  DemScene scene = demPart(def);
  if (!scene.time.dt) {  // the case has a free body (checkDemRun); its impact speed needs the built scene
    if (!(scene.impactSpeed > 0.0)) {
      throw CaseError(
          def.file + ": /time/dt: missing (the automatic DEM step resolves an impact at the impact " +
          "speed, and it is 0 here: every body is at rest, nothing is prescribed to move and there is no " +
          "gravity; give \"dt\" [s], or \"dem\": {\"impact_speed\": [m/s]})");
    }
  }
  return scene;
}

CoupledScene buildCoupledScene(const cases::CaseDef& def) {
  cases::checkCoupledRun(def);
  CoupledScene scene;
  scene.fluid = fluidPart(def);
  scene.dem = demPart(def);
  scene.couplingTorque = def.model.couplingTorque;

  // Leave out the lattice sites inside or within the wall coupling's stand-off of a solid (l/2 for the
  // contact laws: the equilibrium stand-off of Eq. 37 at zero pressure, 5e-7 l absorbing decimal round-off,
  // so that a site exactly at the stand-off is kept; 0 for the dummy particles, which fill the solid from its
  // surface inward: see keepSite).
  const double l = scene.fluid.params.spacing;
  const double standOff =
      std::visit([](auto tag) { return decltype(tag)::type::kFluidStandOffOverL; }, def.model.wallCoupling);
  const double keep = (standOff - 5e-7) * l;
  std::vector<geometry::ConvexPolyhedron> shapes;
  for (const dem::DemBody& b : scene.dem.bodies) shapes.push_back(b.local.transformed(b.body.pose()));
  sph::FluidState<double>& st = scene.fluid.initial;
  std::size_t kept = 0;
  // Dummy particles: each site's lattice cell is in part inside the bodies; the sites kept are as many as the
  // cells' outside volume adds up to, chosen by error diffusion in lattice order (a site is kept when the
  // running sum of outside fractions, less the sites kept, reaches one half). A site whose cell is wholly
  // outside is kept and one wholly inside left out, as before; a site whose cell a face cuts in half (a face
  // on the lattice's sites) is kept every other time, so that the fluid's volume is the box's less the
  // bodies' at any placement of the bodies relative to the lattice (scene.cpp's keepSite; docs/coupling.md).
  double carry = 0.0;
  auto keepSite = [&](const Eigen::Vector3d& x) {
    if (standOff > 0.0) {
      for (std::size_t k = 0; k < shapes.size(); ++k) {
        const Eigen::Vector3d d =
            scene.fluid.domain.minimumImage<double>(Eigen::Vector3d(x - shapes[k].centroid()));
        if (d.norm() > shapes[k].boundingRadius() + keep) continue;
        if (geometry::closestPoint(shapes[k], shapes[k].centroid() + d).signedDistance < keep) return false;
      }
      return true;
    }
    double inside = 0.0;  // of the cell, as a fraction of l³
    const double reach = 0.5 * std::sqrt(3.0) * l;
    for (std::size_t k = 0; k < shapes.size() && inside < 1.0; ++k) {
      const Eigen::Vector3d d =
          scene.fluid.domain.minimumImage<double>(Eigen::Vector3d(x - shapes[k].centroid()));
      if (d.norm() > shapes[k].boundingRadius() + reach) continue;
      inside += geometry::cubeVolumeInside(shapes[k], shapes[k].centroid() + d, l) / (l * l * l);
    }
    const double outside = std::clamp(1.0 - inside, 0.0, 1.0);
    if (outside == 0.0 || outside == 1.0) return outside == 1.0;
    const bool k = carry + outside >= 0.5;
    carry += outside - (k ? 1.0 : 0.0);
    return k;
  };
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (!keepSite(st.x[i])) continue;
    st.x[kept] = st.x[i];
    st.v[kept] = st.v[i];
    st.rho[kept] = st.rho[i];
    ++kept;
  }
  scene.removedParticles = st.size() - kept;
  st.x.resize(kept);
  st.resize(kept);
  scene.fluid.fluidCount = kept;  // a coupled case has no boundary-particle walls (the reader refuses them)
  if (standOff == 0.0 && kept > 0) {
    // Dummy particles: pack the fluid against the bodies' shells (coupling/fluid_packing.hpp), then give the
    // moved particles the initial fields of their new positions.
    std::visit(
        [&](auto kernelTag) {
          using Kernel = typename decltype(kernelTag)::type;
          const double h = scene.fluid.params.h();
          std::vector<Eigen::Vector3d> dummyX;
          std::vector<double> dummyV;
          for (const dem::DemBody& b : scene.dem.bodies) {
            for (const geometry::ShellParticle& p :
                 geometry::shellParticles(b.local, l, Kernel::support * h + 0.5 * l)) {
              Eigen::Vector3d xw = b.body.pose().toWorld(p.position);
              scene.fluid.domain.wrap<double>(xw);
              dummyX.push_back(xw);
              dummyV.push_back(p.volume);
            }
          }
          scene.packing = coupling::packFluid<Kernel>(st.x, dummyX, dummyV, shapes, scene.fluid.domain, h, l);
        },
        def.model.kernel);
    setInitialFields(def, scene.fluid);
  }
  if (kept == 0) {
    throw CaseError(def.file + ": /fluid/region: every one of the " + std::to_string(scene.removedParticles) +
                    " lattice sites lies inside or within the wall coupling's stand-off of a body: there is "
                    "no fluid left");
  }
  checkProfileBins(def, scene.fluid);
  if (def.domain
          ->meanPressureGradientCarriesWeight) {  // the reader checked: periodic along g, every body free
    const double m = scene.fluid.params.mass(), rho0 = scene.fluid.params.eos.rho0;
    double mass = double(kept) * m, volume = double(kept) * m / rho0;
    for (const dem::DemBody& b : scene.dem.bodies) {
      mass += b.body.mass;
      volume += b.local.volume();
    }
    scene.meanPressureGradient = (mass / volume) * def.gravity;
    scene.fluid.params.gravity = def.gravity - scene.meanPressureGradient / rho0;
  }
  return scene;
}

}  // namespace demsph::run
