// A fixed cube submerged in a still column under gravity (data/cases/paper/buoyancy_cube.json): Archimedes'
// ρ g V and the momentum balance of the column at rest.
//
//   - Momentum: at rest, the floor, the lid and the cube together carry the fluid's weight N ρ0 l³ g exactly
//     (the pair forces cancel; the coupling's reactions are equal and opposite).
//   - Buoyancy: ρ g V = 7.23e-8 N. The virtual-particle coupling misses it at the shipped resolution and
//     converges with l (docs/validation.md, "Buoyancy"): 0.678 ρ g V at a/l = 4, 0.84 at 6, 0.904 at 8
//     (observed order 1.75; Richardson-extrapolated 1.00). The default test runs the shipped case (a/l = 4);
//     the `paper` test (BuoyancyPaper) runs a/l = 6 beside it and checks that the deficit shrinks at that
//     order.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cases/case_reader.hpp"
#include "run/run_case.hpp"
#include "run/run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kRho0 = 1130.0, kG = 1e6, kEdge = 4e-6;
constexpr double kBuoyancy = kRho0 * kG * kEdge * kEdge * kEdge;  // 7.232e-8 N

struct Forces {
  double cube = 0, floor = 0, lid = 0;  ///< y components of the window means [N]
  std::size_t particles = 0;
  double spacing = 0;
};

/// The shipped case at spacing l = 10 µm / n (floor and lid tiles of edge l, the cube's centre on a lattice
/// node so that its faces lie midway between two layers, as in the shipped case).
Forces runColumn(int n) {
  json doc = json::parse(readText(sourcePath("data/cases/paper/buoyancy_cube.json")));
  const double l = 10e-6 / n;
  doc["fluid"]["spacing"] = l;
  for (json& b : doc["bodies"]) {
    if (b.contains("tile")) {
      b["shape"]["edge"] = l;
      b["tile"]["counts"] = {n, 1, n};
      b["tile"]["pitch"] = {l, l, l};
      b["position"] = {0.5 * l, b["name"] == "floor" ? -0.5 * l : 20e-6 + 0.5 * l, 0.5 * l};
    } else {
      const double c = std::round(5e-6 / l) * l;  // 5 µm, or the nearest node: faces on the cell boundaries
      b["position"] = {c, 10e-6, c};
    }
  }
  const cases::CaseDef def = cases::parseCase(doc, "buoyancy_cube.json", sourcePath("data/cases/paper"));
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult r = run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
  EXPECT_FALSE(r.unstable) << r.summary.diagnostic;
  EXPECT_EQ(r.summary.insideSolidsMax, 0u);
  Forces f;
  f.spacing = l;
  f.particles = r.summary.fluidParticles;
  for (const io::MonitorResult& m : r.summary.monitors) {
    if (m.name == "cube_force") f.cube = m.mean.at(1);
    if (m.name == "floor_force") f.floor = m.mean.at(1);
    if (m.name == "lid_force") f.lid = m.mean.at(1);
  }
  fs::remove_all(dir);
  return f;
}

/// At rest the walls and the cube carry the fluid's weight: −(F_floor + F_lid + F_cube) = N ρ0 l³ g. The
/// residual is the column's mean acceleration over the window (its slow relaxation next to the walls):
/// measured 2e-5 of the weight at a/l = 4; tolerance 1e-3 (2.2e-9 N: in absolute terms the buoyancy's 3 %
/// target).
void expectWeightCarried(const Forces& f) {
  const double weight = double(f.particles) * kRho0 * f.spacing * f.spacing * f.spacing * kG;
  EXPECT_NEAR(-(f.floor + f.lid + f.cube) / weight, 1.0, 1e-3)
      << "floor " << f.floor << " N, lid " << f.lid << " N, cube " << f.cube << " N, weight " << weight
      << " N";
}

// The shipped case (a/l = 4, 8 µs). The buoyancy target (3 %) is missed here at 0.678 ρ g V; the bounds check
// the pressure's transmission through the coupling: below the target's +3 % (the coupling adds no force of
// its own) and above 0.6 (a third of the measured deficit again: a lost face, a reversed or missing
// repulsion, a column not yet relaxed fail it; the lattice misaligned with the cube gave −1.0).
TEST(Buoyancy, TheColumnCarriesItsWeightAndPushesTheCubeUp) {
  const Forces f = runColumn(10);
  expectWeightCarried(f);
  EXPECT_GT(f.cube / kBuoyancy, 0.6);
  EXPECT_LT(f.cube / kBuoyancy, 1.03);
  std::cout << "buoyancy at a/l = 4: " << f.cube / kBuoyancy << " rho g V\n";
}
// a/l = 4 and 6: the deficit 1 − F/(ρ g V) shrinks by (4/6)^p with the observed order p = 1.75 of the
// three-resolution study (ratio 0.49); accepted for p in [1, 3], ratio 0.30 … 0.67 — slower than first order
// or faster than third would mean the l = 2/3 µm case measures something else. Each level carries its weight.
TEST(BuoyancyPaper, TheDeficitShrinksWithTheSpacing) {
  const Forces coarse = runColumn(10);
  const Forces fine = runColumn(15);
  expectWeightCarried(coarse);
  expectWeightCarried(fine);
  const double d0 = 1.0 - coarse.cube / kBuoyancy, d1 = 1.0 - fine.cube / kBuoyancy;
  std::cout << "buoyancy: " << coarse.cube / kBuoyancy << " (a/l = 4), " << fine.cube / kBuoyancy
            << " (a/l = 6) rho g V\n";
  ASSERT_GT(d0, 0.0);
  EXPECT_GT(d1 / d0, std::pow(4.0 / 6.0, 3.0));
  EXPECT_LT(d1 / d0, 4.0 / 6.0);
}

}  // namespace
}  // namespace demsph::verification
