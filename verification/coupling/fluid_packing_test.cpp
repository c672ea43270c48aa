// The fluid a dummy-particle case starts with (reference/run/scene.cpp, coupling/fluid_packing.hpp): as many
// lattice sites as the bodies leave room for, at any placement of a body against the lattice, and packed
// against the bodies' shells. Independent values: the box's volume less the bodies' (exact geometry), the
// unbroken lattice, and the kernel sum Σ V W of the fluid and the dummy particles, 1 where they fill space.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cases/case_reader.hpp"
#include "geometry/shell_particles.hpp"
#include "kernels/smoothing/cubic_spline.hpp"
#include "run/run_test_support.hpp"
#include "run/scene.hpp"

namespace demsph::verification {
namespace {

using geometry::Vec3;
using nlohmann::json;

constexpr double kL = 1e-6;

/// A fixed cube of edge 4 l (or an icosahedron) in a periodic 12 l box of fluid, centred at `centre`, turned
/// by `angle` about (1, 1, 1), with the dummy-particle coupling.
json cubeInBox(const Vec3& centre, double angle, bool icosahedron = false) {
  json doc = json::parse(R"({
    "name": "packing",
    "bodies": [{"name": "cube", "shape": {"type": "cube", "edge": 4e-6}, "density": 3210,
                "material": {"E": 4e11, "nu": 0.2}, "motion": "fixed"}],
    "model": {"wall_coupling": "dummy_particles"},
    "fluid": {"density": 1130, "viscosity": 0.09, "eos": {"B": 1e7}, "spacing": 1e-6,
              "region": {"box": [[0, 0, 0], [12e-6, 12e-6, 12e-6]]}},
    "domain": {"box": [[0, 0, 0], [12e-6, 12e-6, 12e-6]], "periodic": ["x", "y", "z"]},
    "time": {"end": 1e-8}})");
  if (icosahedron) doc["bodies"][0]["shape"] = {{"type", "icosahedron"}, {"circumradius", 2e-6}};
  doc["bodies"][0]["position"] = {centre.x(), centre.y(), centre.z()};
  const double s = std::sin(0.5 * angle) / std::sqrt(3.0);
  doc["bodies"][0]["orientation"] = {std::cos(0.5 * angle), s, s, s};
  return doc;
}

run::CoupledScene sceneOf(const json& doc) {
  return run::buildCoupledScene(cases::parseCase(doc, "packing.json", "."));
}

// The sites kept fill the box less the body: N l³ = V_box − V within one site, whether the faces lie between
// lattice sites, on them (a tie at every face site) or anywhere, and however the body is turned (error
// diffusion rounds the running sum of the cells' outside fractions; one site of rounding at the end).
TEST(FluidPacking, TheFluidFillsTheBoxLessTheBodyAtAnyPlacement) {
  const double box = std::pow(12e-6, 3);
  for (const bool ico : {false, true})
    for (const Vec3& centre :
         {Vec3(6e-6, 6e-6, 6e-6), Vec3(6.5e-6, 6.5e-6, 6.5e-6), Vec3(6.25e-6, 6.4e-6, 5.9e-6)})
      for (const double angle : {0.0, 1.3}) {
        const run::CoupledScene s = sceneOf(cubeInBox(centre, angle, ico));
        const double volume = s.dem.bodies[0].local.volume();
        EXPECT_NEAR(double(s.fluid.fluidCount), (box - volume) / (kL * kL * kL), 1.0)
            << (ico ? "icosahedron" : "cube") << " at " << centre.transpose() << ", turned " << angle;
      }
}

// A cube whose faces lie midway between lattice layers leaves the lattice unbroken: 4³ sites removed, the
// packing finds nothing to move (one step, no shift) and every site is where the lattice put it.
TEST(FluidPacking, AnUnbrokenLatticeIsLeftAsItIs) {
  const run::CoupledScene s = sceneOf(cubeInBox(Vec3(6e-6, 6e-6, 6e-6), 0.0));
  EXPECT_EQ(s.removedParticles, 64u);
  EXPECT_EQ(s.packing.iterations, 1u);
  EXPECT_LT(s.packing.lastShift, 1e-12 * kL);
  for (const Vec3& x : s.fluid.initial.x)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::fmod(x[k] / kL, 1.0), 0.5, 1e-9);
}

/// Σ_b V_b W_ab over the fluid (V = l³) and the dummy particles at fluid particle a (brute force).
double kernelSum(const run::CoupledScene& s, std::size_t a,
                 const std::vector<geometry::ShellParticle>& dummies, const dem::DemBody& b) {
  const double h = 1.5 * kL;
  const Vec3 xa = s.fluid.initial.x[a];
  double sum = 0.0;
  for (const Vec3& xb : s.fluid.initial.x) {
    const double r = s.fluid.domain.minimumImage<double>(Vec3(xa - xb)).norm();
    if (r < 2 * h) sum += kL * kL * kL * kernels::kernelW<kernels::CubicSpline>(r, h);
  }
  for (const geometry::ShellParticle& p : dummies) {
    const double r = s.fluid.domain.minimumImage<double>(Vec3(xa - b.body.pose().toWorld(p.position))).norm();
    if (r < 2 * h) sum += p.volume * kernels::kernelW<kernels::CubicSpline>(r, h);
  }
  return sum;
}

// With the cube's faces on the lattice's sites the kept sites stand l/2 from the shell's first layer at some
// faces and 3l/2 at others; the packing evens them out. Measured on the fluid within 1.5 l of the cube after
// packing: Σ V W in 0.9989 … 1.0140 (on the unbroken lattice of the aligned cube it is 1.0018 everywhere, the
// lattice sum of the cubic spline at h = 1.5 l); the bound ±0.03 is twice the largest deviation measured. No
// particle ends inside the cube (four stay on its edges, where the dummy particles' push and the fluid's
// balance: on the surface counts as outside, as the coupling counts it).
TEST(FluidPacking, ThePackingFillsTheKernelNextToABodyOnTheLatticeSites) {
  json doc = cubeInBox(Vec3(6.5e-6, 6.5e-6, 6.5e-6), 0.0);
  const run::CoupledScene s = sceneOf(doc);
  ASSERT_GT(s.packing.iterations, 1u);
  const dem::DemBody& cube = s.dem.bodies[0];
  const std::vector<geometry::ShellParticle> dummies = geometry::shellParticles(cube.local, kL, 3.5 * kL);
  double lo = 2.0, hi = 0.0;
  std::size_t near = 0;
  const geometry::ConvexPolyhedron world = cube.local.transformed(cube.body.pose());
  for (std::size_t a = 0; a < s.fluid.fluidCount; ++a) {
    const Vec3 d = s.fluid.domain.minimumImage<double>(Vec3(s.fluid.initial.x[a] - world.centroid()));
    double outside = -1e300;
    for (const geometry::Face& f : world.faces())
      outside = std::max(outside, f.plane.signedDistance(world.centroid() + d));
    EXPECT_GE(outside, -1e-12 * kL) << "particle " << a << " inside the cube at "
                                    << s.fluid.initial.x[a].transpose() / kL;
    if (outside > 1.5 * kL) continue;  // the first layer and a half
    ++near;
    const double sum = kernelSum(s, a, dummies, cube);
    lo = std::min(lo, sum);
    hi = std::max(hi, sum);
  }
  ASSERT_GT(near, 100u);
  {  // the unbroken lattice next to the aligned cube, for the comment's comparison
    const run::CoupledScene aligned = sceneOf(cubeInBox(Vec3(6e-6, 6e-6, 6e-6), 0.0));
    const dem::DemBody& c = aligned.dem.bodies[0];
    const std::vector<geometry::ShellParticle> shell = geometry::shellParticles(c.local, kL, 3.5 * kL);
    double alo = 2.0, ahi = 0.0;
    for (std::size_t a = 0; a < aligned.fluid.fluidCount; a += 7) {
      const double sum = kernelSum(aligned, a, shell, c);
      alo = std::min(alo, sum);
      ahi = std::max(ahi, sum);
    }
    EXPECT_NEAR(alo, 1.0018, 1e-4);
    EXPECT_NEAR(ahi, 1.0018, 1e-4);
    std::cout << "kernel sum on the unbroken lattice: " << alo << " ... " << ahi << "\n";
  }
  EXPECT_GT(lo, 0.97);
  EXPECT_LT(hi, 1.03);
  std::cout << "kernel sum next to the cube after packing: " << lo << " ... " << hi << "\n";
}

}  // namespace
}  // namespace demsph::verification
