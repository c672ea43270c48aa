// Boundary-particle walls (fluid.walls; the walls of LIGGGHTS and Morris et al. 1997): the case keys and
// their errors, the scene's particles, the solver's treatment (walls keep their velocity, the fluid's
// momentum changes by exactly the walls' reactions), and the Couette flow of data/cases/liggghts against
// LIGGGHTS 3.8 on the deck `demsph export liggghts` writes for it (data/reference/
// liggghts_couette_boundary_particles.json: 8.5505e-6 N on the fixed wall).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "cases/case_reader.hpp"
#include "kernels/registry.hpp"
#include "reference_data.hpp"
#include "run/run_case.hpp"
#include "run/scene.hpp"
#include "run_test_support.hpp"
#include "sph/fluid_solver.hpp"

namespace demsph::verification {
namespace {

using namespace demsph::cases;
using nlohmann::json;
namespace fs = std::filesystem;

const fs::path kCase = sourcePath("data/cases/liggghts/couette_boundary_particles.json");

json shipped() {
  return json::parse(readText(kCase));
}

CaseDef parse(const json& doc) {
  return parseCase(doc, "couette_boundary_particles.json", kCase.parent_path());
}

void expectError(const json& doc, const std::vector<std::string>& parts) {
  const std::string message = caseErrorOf(doc);
  for (const std::string& part : parts)
    EXPECT_TRUE(contains(message, part)) << "message: " << message << "\nexpected to contain: " << part;
}

// ---- the case keys
// -----------------------------------------------------------------------------------------

TEST(BoundaryParticleWalls, KeysAreReadAndTheSceneAppendsTheWallsLattices) {
  const CaseDef def = parse(shipped());
  ASSERT_EQ(def.fluid->walls.size(), 2u);
  EXPECT_EQ(def.fluid->walls[0].name, "lower");
  EXPECT_EQ(def.fluid->walls[0].velocity, Vec3::Zero());  // default: fixed
  EXPECT_EQ(def.fluid->walls[1].velocity, Vec3(5.0, 0.0, 0.0));
  const VelocityProfileMonitor* profile = nullptr;
  for (const MonitorDef& m : def.monitors)
    if (m.name == "velocity_profile") profile = std::get_if<VelocityProfileMonitor>(&m.kind);
  ASSERT_NE(profile, nullptr);
  ASSERT_TRUE(profile->range.has_value());
  EXPECT_EQ((*profile->range)[0], 0.5e-6);

  // 20 × 9 × 10 fluid sites, then 20 × 3 × 10 per wall (the deck's 1800 + 2 × 600): the walls at y = −2, −1,
  // 0 µm and 10, 11, 12 µm (lattice lo + (i + ½) l of each region), the fluid at 1 … 9 µm.
  const run::FluidScene scene = run::buildFluidScene(def);
  ASSERT_EQ(scene.fluidCount, 1800u);
  ASSERT_EQ(scene.walls.size(), 2u);
  EXPECT_EQ(scene.walls[0].first, 1800u);
  EXPECT_EQ(scene.walls[0].count, 600u);
  EXPECT_EQ(scene.walls[1].first, 2400u);
  EXPECT_EQ(scene.walls[1].count, 600u);
  ASSERT_EQ(scene.initial.size(), 3000u);
  for (std::size_t i = 0; i < scene.initial.size(); ++i) {
    const double y = scene.initial.x[i].y() * 1e6;
    const double layer = std::round(y);
    ASSERT_NEAR(y, layer, 1e-9) << i;
    const bool lower = i >= 1800 && i < 2400, upper = i >= 2400;
    const double first = lower ? -2 : upper ? 10 : 1, last = lower ? 0 : upper ? 12 : 9;
    EXPECT_GE(layer, first) << i;
    EXPECT_LE(layer, last) << i;
    EXPECT_EQ(scene.initial.v[i].x(), upper ? 5.0 : 0.0) << i;
    EXPECT_EQ(scene.initial.rho[i], 1130.0);
  }
}

TEST(BoundaryParticleWalls, ProblemsAreErrorsNamingThePath) {
  json doc = shipped();
  doc["fluid"]["walls"][0]["region"]["box"][1][1] = 1.5e-6;  // reaches into the fluid's first layer
  expectError(doc, {"/fluid/walls/0/region/box", "overlaps the fluid region"});
  doc = shipped();
  doc["fluid"]["walls"][1]["name"] = "lower";
  expectError(doc, {"/fluid/walls/1/name", "\"lower\" names an earlier wall too"});
  doc = shipped();
  doc["fluid"]["walls"][1]["region"]["box"][1][1] = 14e-6;
  expectError(doc, {"/fluid/walls/1/region/box", "does not fit the domain", "along y"});
  doc = shipped();
  doc["fluid"]["walls"] = json::array();
  expectError(doc, {"/fluid/walls", "a non-empty array of walls"});
  doc = shipped();
  doc["fluid"]["walls"][0]["colour"] = "red";
  expectError(doc, {"/fluid/walls/0/colour", "unknown key"});
  doc = shipped();
  doc["monitors"]["lower_force"]["wall"] = "floor";
  expectError(doc, {"/monitors/lower_force/wall", "one of \"lower\", \"upper\"", "\"floor\""});
  doc = shipped();
  doc["fluid"].erase("walls");
  expectError(doc, {"/monitors/lower_force/wall", "the fluid has no \"walls\""});
  doc = shipped();
  doc["monitors"]["velocity_profile"]["range"] = {9.5e-6, 0.5e-6};
  expectError(doc, {"/monitors/velocity_profile/range", "hi > lo"});
  doc = shipped();
  doc["bodies"] = json::parse(R"([{"name": "grain", "shape": {"type": "cube", "edge": 1e-6},
      "position": [10e-6, 5e-6, 5e-6], "density": 3210, "material": {"E": 4e11, "nu": 0.2}, "motion": "fixed"}])");
  expectError(doc, {"/fluid/walls", "boundary-particle walls are for fluid cases"});
}

// ---- the solver
// ----------------------------------------------------------------------------------------------

using Solver =
    sph::FluidSolver<kernels::CubicSpline, kernels::TaitEos, kernels::ArtificialViscosityLiggghts, double>;

/// The shipped scene shortened to a 10 µm periodic x (1500 particles), with gravity along x (so that the
/// walls' reactions include a body-force balance) and a random initial velocity of the fluid.
Solver shortSolver(std::size_t& fluidCount) {
  json doc = shipped();
  for (json* box : {&doc["domain"]["box"], &doc["fluid"]["region"]["box"],
                    &doc["fluid"]["walls"][0]["region"]["box"], &doc["fluid"]["walls"][1]["region"]["box"]})
    (*box)[1][0] = 10e-6;
  const CaseDef def = parse(doc);
  run::FluidScene scene = run::buildFluidScene(def);
  std::uint32_t seed = 12345;
  auto uniform = [&] {
    seed = seed * 1664525u + 1013904223u;
    return double(seed) / 4294967296.0 - 0.5;
  };
  for (std::size_t i = 0; i < scene.fluidCount; ++i)
    scene.initial.v[i] += Eigen::Vector3d(uniform(), uniform(), uniform());
  fluidCount = scene.fluidCount;
  scene.params.gravity = Eigen::Vector3d(1e6, 0.0, 0.0);
  return Solver(scene.params, kernels::ArtificialViscosityLiggghts::Params{11.289, 0.0, -1.0}, scene.domain,
                scene.initial, scene.fluidCount);
}

// The walls move at their velocity exactly (their a is zeroed: v½ = v_est = v) and their positions advance
// by v dt (x += dt v; the periodic wrap along x is exact for the fixed wall and moves the upper one by whole
// box lengths). The fluid's momentum changes by the walls' reactions and gravity only: over one Verlet step
// ΔP = ½ dt Σ_fluid m (a_n + a_n+1), and Σ over all particles of the pair forces is zero (antisymmetric), so
// ΔP = N m g dt − ½ dt m Σ_walls (b_n + b_n+1), b the walls' pair accelerations. Round-off: the sums of 1500
// terms of size m |a| ~ 1e-15 × 1e8 N: tolerance 1e-9 of the per-step change.
TEST(BoundaryParticleWalls, WallsKeepTheirVelocityAndTakeTheFluidsReactions) {
  std::size_t nf = 0;
  Solver solver = shortSolver(nf);
  const auto& s = solver.state();
  ASSERT_EQ(solver.firstBoundary(), nf);
  const std::size_t n = s.size();
  const std::vector<Eigen::Vector3d> x0(s.x.begin(), s.x.end());
  const double dt = 1e-9, m = s.mass;
  auto fluidMomentum = [&] {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < nf; ++i) p += m * s.v[i];
    return p;
  };
  auto wallSum = [&] {
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (const auto& a : solver.boundaryAccelerations()) b += a;
    return b;
  };
  const Eigen::Vector3d g(1e6, 0.0, 0.0);
  for (int step = 0; step < 20; ++step) {
    const Eigen::Vector3d p0 = fluidMomentum(), b0 = wallSum();
    solver.step(dt);
    const Eigen::Vector3d dp = fluidMomentum() - p0;
    const Eigen::Vector3d expected = double(nf) * m * g * dt - 0.5 * dt * m * (b0 + wallSum());
    ASSERT_LT((dp - expected).norm(), 1e-9 * expected.norm()) << "step " << step;
    ASSERT_GT(wallSum().norm(), 0.0);  // the walls do feel the fluid
  }
  for (std::size_t i = nf; i < n; ++i) {
    const bool upper = s.x[i].y() > 9e-6;
    ASSERT_EQ(s.v[i], Eigen::Vector3d(upper ? 5.0 : 0.0, 0.0, 0.0)) << i;
    ASSERT_EQ(s.a[i], Eigen::Vector3d::Zero()) << i;
    Eigen::Vector3d d = s.x[i] - x0[i];
    d.x() -= 10e-6 * std::round(d.x() / 10e-6);  // the periodic wrap
    ASSERT_NEAR(d.x(), upper ? std::fmod(20 * 5.0 * dt, 10e-6) : 0.0, 1e-18) << i;
    ASSERT_EQ(d.y(), 0.0) << i;
    ASSERT_EQ(d.z(), 0.0) << i;
  }
}

// ---- the Couette flow against LIGGGHTS
// ------------------------------------------------------------------------

// The shipped case (5 µs): the fluid's force on each wall, mean of the last 1 µs, against LIGGGHTS 3.8 on the
// exported deck (data/reference/liggghts_couette_boundary_particles.json, recorded by the live cross-check
// verification/liggghts/couette_cross_check_test.cpp): issue 6's tolerance 2 %. The integrators differ in
// detail (LIGGGHTS: pair forces with v½, density by a full Euler step; here: v_est and two half steps), which
// the steady state does not see (measured: 1e-4). Velocity profile: every bin within 1 % of the 5 m/s wall
// speed of LIGGGHTS' (issue 6; measured 3e-4 m/s). Density range at the end within LIGGGHTS' widened by
// 1 kg/m³ (measured 0.01 kg/m³).
TEST(BoundaryParticleWallsPaper, CouetteForceAndProfileAgreeWithLiggghts) {
  const CaseDef def = readCase(kCase);
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult r = run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
  ASSERT_FALSE(r.unstable) << r.summary.diagnostic;
  const std::string ref = "liggghts_couette_boundary_particles";
  const double lower = verification::referenceValue(ref, "lower_wall_force_x", "N");
  const double upper = verification::referenceValue(ref, "upper_wall_force_x", "N");
  const std::vector<double> profile = verification::referenceArray(ref, "velocity_profile_x", "m/s");
  int checked = 0;
  for (const io::MonitorResult& m : r.summary.monitors) {
    if (m.name == "lower_force") {
      std::cout << "fixed-wall force " << m.mean[0] << " N (LIGGGHTS " << lower << " N, analytic 9.0e-6 N)\n";
      EXPECT_NEAR(m.mean[0] / lower, 1.0, 0.02);
      ++checked;
    }
    if (m.name == "upper_force") {
      EXPECT_NEAR(m.mean[0] / upper, 1.0, 0.02);
      ++checked;
    }
    if (m.name == "velocity_profile") {
      ASSERT_EQ(m.mean.size(), profile.size());
      for (std::size_t b = 0; b < profile.size(); ++b)
        EXPECT_NEAR(m.mean[b], profile[b], 0.05) << "bin " << b;
      ++checked;
    }
    if (m.name == "density") {
      EXPECT_GT(m.final[0], verification::referenceValue(ref, "final_density_min", "kg/m^3") - 1.0);
      EXPECT_LT(m.final[1], verification::referenceValue(ref, "final_density_max", "kg/m^3") + 1.0);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4)
      << "the case lost one of the monitors lower_force, upper_force, velocity_profile, density";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace demsph::verification
