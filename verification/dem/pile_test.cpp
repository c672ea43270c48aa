// A pile of random grains (the paper's 18-plane abrasive shapes) poured into a box of fixed walls settles:
// its kinetic energy falls below a bound of rest, and no grain tunnels through the floor or a wall. The
// bound: the smoothed Coulomb law lets held grains creep at ~v_r (kernels/contact/smoothed_coulomb.hpp), so
// a pile at rest keeps KE ≲ ½ N m v_r²; we require KE < 10⁻⁴ N m g R (two orders below the drop energy scale
// N m g R · 10⁻², and above the creep floor ~10⁻⁶ N m g R here). No tunnelling: every vertex of every grain
// stays above the floor's top face and inside the walls, to within 10 % of a grain radius (the soft contacts
// overlap by 4–7 % under the pile's weight: measured 0.042 R for the default 8 grains at E = 3e5 Pa, 0.071 R
// for the 216-grain pile at 1e6 Pa).
#include <gtest/gtest.h>

#include <iostream>

#include "dem/dem_scenes.hpp"
#include "geometry/geometry_oracles.hpp"
#include "kernels/registry.hpp"

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
namespace k = demsph::kernels;
using g::Vec3;

struct PileResult {
  double kineticEnergy = 0.0;  ///< [J] at the end
  double energyScale = 0.0;    ///< N m g R [J]
  double lowestVertex = 0.0;   ///< min z over all grain vertices [m] (floor top at 0)
  double widestVertex = 0.0;   ///< max |x|, |y| over all grain vertices [m] (walls at ±W/2)
  double halfWidth = 0.0;      ///< W/2 [m]
  double radius = 0.0;         ///< grain size R [m]
  std::size_t contacts = 0;
};

PileResult settlePile(int nx, int layers, double endTime, double E = 1e6) {
  using Solver = dem::DemSolver<k::HalfspaceOverlap, k::GeneralizedHertz, k::SmoothedCoulomb>;
  const double R = 5e-3, rho = 2500, gmag = 9.81;
  const k::Material grain{E, 0.3, 2.0, 0.5}, wall{E, 0.3, 2.0, 0.5};
  Rng rng(314159);
  std::vector<dem::DemBody> bodies;
  const double pitch = 2.6 * R, W = nx * pitch, t = 2 * R, H = (layers + 2) * pitch;
  bodies.push_back(makeFloor(Vec3(W + 2 * t, W + 2 * t, t), 0.0, wall));
  for (int side = 0; side < 4; ++side) {
    const int axis = side / 2;
    const double sign = side % 2 ? 1.0 : -1.0;
    Vec3 size = Vec3(W + 2 * t, W + 2 * t, H);
    size[axis] = t;
    Vec3 at(0, 0, 0.5 * H);
    at[axis] = sign * (0.5 * W + 0.5 * t);
    bodies.push_back(makeBody("wall", g::shapes::box(size), 1000, g::Pose{at, g::Quat::Identity()}, wall,
                              dem::Motion::Fixed));
  }
  double mass = 0.0;
  for (int z = 0; z < layers; ++z)
    for (int y = 0; y < nx; ++y)
      for (int x = 0; x < nx; ++x) {
        const g::ConvexPolyhedron shape =
            g::shapes::randomGrain({18, std::uint64_t(rng.uniformInt(0, 1 << 30)), R, 0.7});
        const Vec3 at(-0.5 * W + (x + 0.5) * pitch, -0.5 * W + (y + 0.5) * pitch, (z + 1.0) * pitch);
        bodies.push_back(makeBody("grain", shape, rho, g::Pose{at, rng.rotation()}, grain));
        bodies.back().body.v = 0.05 * rng.unitVector();
        mass += bodies.back().body.mass;
      }
  const std::size_t grains = static_cast<std::size_t>(nx * nx * layers);
  Solver solver(std::move(bodies), dem::DemParams{Vec3(0, 0, -gmag), {}, 1e-3});
  const double dt = solver.contactTimeStep(std::sqrt(2 * gmag * H));
  const auto steps = static_cast<long>(endTime / dt);
  for (long s = 0; s < steps; ++s) solver.step(dt);
  PileResult r;
  r.kineticEnergy = solver.kineticEnergy();
  r.energyScale = mass * gmag * R;
  r.halfWidth = 0.5 * W;
  r.radius = R;
  r.lowestVertex = std::numeric_limits<double>::infinity();
  for (std::size_t i = 5; i < 5 + grains; ++i)
    for (const Vec3& v : solver.worldShape(i).vertices()) {
      r.lowestVertex = std::min(r.lowestVertex, v.z());
      r.widestVertex = std::max({r.widestVertex, std::abs(v.x()), std::abs(v.y())});
    }
  r.contacts = solver.contacts().size();
  std::cout << grains << " grains, " << steps << " steps of " << dt
            << " s: KE/(N m g R) = " << r.kineticEnergy / r.energyScale << ", lowest vertex "
            << r.lowestVertex / R << " R, widest " << (r.widestVertex - r.halfWidth) / R
            << " R beyond the wall faces, " << r.contacts << " contacts\n";
  return r;
}

void expectSettled(const PileResult& r) {
  EXPECT_LT(r.kineticEnergy, 1e-4 * r.energyScale);
  EXPECT_GT(r.lowestVertex, -0.1 * r.radius);
  EXPECT_LT(r.widestVertex, r.halfWidth + 0.1 * r.radius);
  EXPECT_GT(r.contacts, 0u);
}

TEST(DemPile, EightGrainsSettleWithoutTunnelling) {
  expectSettled(settlePile(2, 2, 0.4, 3e5));
}
// Label `slow` (its suite's name, verification/CMakeLists.txt): 75 s in Release.
TEST(DemPileSlow, TwoHundredGrainsSettleWithoutTunnelling) {
  expectSettled(settlePile(6, 6, 0.6));
}

}  // namespace
}  // namespace demsph::verification
