// The Hertz collision cross-check (issue 6, docs/cross-check.md): data/cases/liggghts/sphere_collision.json,
// two equal true spheres head-on, with restitution e = 1, 0.9, 0.5 at relative speeds 1 and 5 m/s, exported
// to a LIGGGHTS deck (pair gran model hertz, fix nve/sphere) and run by LIGGGHTS 3.8 and by demsph
// (normal_law hertz_liggghts). Labels `liggghts` and `long` (6 s in Release, many minutes under the
// sanitizers: the oracle's bisection); skipped when `liggghts` is not on PATH.
//
// Three columns per case, each quantity (contact time = steps with a force × dt, peak |F|, rebound speed):
//   analytic: Hertz theory (e = 1) or the ODE oracle of verification/analytic/collision.hpp for LIGGGHTS'
//             law (e < 1), whose rebound is exactly e·v;
//   LIGGGHTS and demsph hertz_liggghts: the same law and the same Verlet step, so equal to round-off
//             (asserted to 2e-13 relative and the same step count for the contact time; measured 3.1e-14
//             and the same count) and within
//             0.5 % of the analytic column (issue 6);
//   the paper's model: generalized_hertz on the same spheres with the damping c that gives e at that speed
//             (found with the oracle), against the oracle within 0.5 %.
// The table is printed for docs/cross-check.md.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "analytic/collision.hpp"
#include "cases/case_reader.hpp"
#include "geometry/mass_properties.hpp"
#include "kernels/contact/material.hpp"
#include "liggghts/liggghts_process.hpp"
#include "run/run_case.hpp"
#include "run/run_test_support.hpp"

namespace demsph {
namespace {

using nlohmann::json;

constexpr double kR = 1e-3, kRho = 2500.0, kE = 1e8, kNu = 0.3, kDt = 5e-8;

struct Collision {
  double contactTime = 0.0;  ///< [s]
  double peakForce = 0.0;    ///< [N]
  double rebound = 0.0;      ///< relative separation speed at the end [m/s]
};

/// From the force on a1 and the two velocities, row by row (time, Fx, va1x, va2x).
Collision measure(const std::vector<std::array<double, 4>>& rows) {
  Collision c;
  long contact = 0;
  for (const auto& r : rows) {
    if (r[1] != 0.0) ++contact;
    c.peakForce = std::max(c.peakForce, std::abs(r[1]));
  }
  EXPECT_FALSE(rows.empty());
  if (!rows.empty()) c.rebound = rows.back()[3] - rows.back()[2];
  c.contactTime = double(contact) * kDt;
  return c;
}

/// The shipped case with restitution e (or, for the paper's law, damping c) and relative speed v.
cases::CaseDef collisionCase(double e, double v, std::optional<double> paperDamping = std::nullopt) {
  json doc = json::parse(
      verification::readText(verification::sourcePath("data/cases/liggghts/sphere_collision.json")));
  for (int i = 0; i < 2; ++i) {
    json& b = doc["bodies"][i];
    b["velocity"][0] = (i == 0 ? 0.5 : -0.5) * v;
    if (paperDamping) {
      b["material"].erase("restitution");
      b["material"]["damping"] = *paperDamping;
    } else {
      b["material"]["restitution"] = e;
    }
  }
  if (paperDamping) doc["model"]["normal_law"] = "generalized_hertz";
  return cases::parseCase(doc, verification::sourcePath("data/cases/liggghts/sphere_collision.json").string(),
                          verification::sourcePath("data/cases/liggghts"));
}

Collision runDemsph(const cases::CaseDef& def) {
  const fs::path dir = verification::freshDir();
  std::ostringstream log;
  const run::RunResult r = run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
  EXPECT_FALSE(r.unstable) << r.summary.diagnostic;
  std::ifstream in(dir / "series.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "time,force_a1_x,force_a1_y,force_a1_z,velocity_a1_x,velocity_a1_y,velocity_a1_z,velocity_a2_x,"
            "velocity_a2_y,velocity_a2_z");
  std::vector<std::array<double, 4>> rows;
  while (std::getline(in, line)) {
    std::vector<double> x;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) x.push_back(std::stod(cell));
    if (x.size() == 10) rows.push_back({x[0], x[1], x[4], x[7]});
  }
  fs::remove_all(dir);
  return measure(rows);
}

Collision runLiggghts(const fs::path& liggghts, const cases::CaseDef& def, const std::string& tag) {
  cases::LiggghtsDeck deck;
  const fs::path dir = exportAndRun(liggghts, def, "spheres_" + tag, deck);
  EXPECT_EQ(deck.steps, 8000);
  const auto force = rows(dir / "monitor_force_a1.txt"), va = rows(dir / "monitor_velocity_a1.txt"),
             vb = rows(dir / "monitor_velocity_a2.txt");
  EXPECT_EQ(force.size(), 8000u);
  std::vector<std::array<double, 4>> out;
  for (std::size_t i = 0; i < force.size() && i < va.size() && i < vb.size(); ++i)
    out.push_back({std::stod(force[i][0]), std::stod(force[i][1]), std::stod(va[i][1]), std::stod(vb[i][1])});
  fs::remove_all(dir);
  return measure(out);
}

double Estar() {
  kernels::Material m;
  m.E = kE;
  m.nu = kNu;
  return kernels::contactModulus(m, m);
}
double mStar() {
  return 0.5 * geometry::sphereMassProperties(kR, kRho).mass;
}

/// The paper's damping c [s/m] whose collision at v rebounds at e v (bisection on the oracle at 1e-8, to
/// 1e-6 relative in c: the test compares the run with the oracle at the c found, so c need not be exact).
double paperDampingFor(double e, double v) {
  auto restitution = [&](double c) {
    return analytic::collide(mStar(), v, analytic::generalizedHertzSphereForce(Estar(), kR, kR, c), 1e-8)
               .reboundSpeed /
           v;
  };
  double lo = 0.0, hi = 1.0 / v;
  while (restitution(hi) > e) hi *= 2.0;
  for (int i = 0; i < 60 && hi - lo > 1e-6 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (restitution(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void expectWithin(const Collision& c, const analytic::CollisionResult& a, double rel, const char* what) {
  EXPECT_NEAR(c.contactTime / a.contactTime, 1.0, rel) << what;
  EXPECT_NEAR(c.peakForce / a.peakForce, 1.0, rel) << what;
  EXPECT_NEAR(c.rebound / a.reboundSpeed, 1.0, rel) << what;
}

TEST(LiggghtsCrossCheck, HertzSphereCollisionsGiveLiggghtsNumbersAndTheory) {
  const fs::path liggghts = findLiggghts();
  if (liggghts.empty()) GTEST_SKIP() << "liggghts is not on PATH: the cross-check was not run";
  std::cout
      << std::setprecision(6)
      << "| e | v [m/s] | quantity | analytic | LIGGGHTS | demsph hertz_liggghts | paper model (c [s/m]) | "
         "its oracle |\n";
  for (double e : {1.0, 0.9, 0.5})
    for (double v : {1.0, 5.0}) {
      const std::string tag = std::to_string(e) + "_" + std::to_string(v);
      SCOPED_TRACE("e = " + std::to_string(e) + ", v = " + std::to_string(v) + " m/s");
      // The analytic column: Hertz for e = 1 (the closed form), the oracle of LIGGGHTS' law otherwise.
      analytic::CollisionResult analytic =
          analytic::collide(mStar(), v, analytic::hertzLiggghtsForce(Estar(), 0.5 * kR, mStar(), e));
      if (e == 1.0) {
        const analytic::HertzImpact h = analytic::hertzImpact(Estar(), 0.5 * kR, mStar(), v);
        analytic = {h.contactTime, h.peakForce, v, h.maxDepth};
      }
      const Collision theirs = runLiggghts(liggghts, collisionCase(e, v), tag);
      const Collision mine = runDemsph(collisionCase(e, v));
      // Same law, same integrator: round-off only. Measured (LIGGGHTS 3.8, Debian's build): the same number
      // of contact steps in all six cases, peak force and rebound within 3.1e-14 relative (largest of the
      // 12). Tolerances: the same step count (half a step), and 2e-13 relative, about 6 × the measured
      // agreement (the two codes order the same operations differently over 8000 steps; 1e-9 was 3e4 × it).
      EXPECT_NEAR(mine.contactTime, theirs.contactTime, 0.5 * kDt);
      EXPECT_NEAR(mine.peakForce / theirs.peakForce, 1.0, 2e-13);
      EXPECT_NEAR(mine.rebound / theirs.rebound, 1.0, 2e-13);
      std::cout << "e = " << e << ", v = " << v << ": demsph/LIGGGHTS - 1: peak "
                << mine.peakForce / theirs.peakForce - 1.0 << ", rebound "
                << mine.rebound / theirs.rebound - 1.0 << "; contact steps differ by "
                << std::lround((mine.contactTime - theirs.contactTime) / kDt) << "\n";
      // Both against theory within 0.5 % (issue 6): the rebound is e v (exact for this law, the oracle).
      expectWithin(theirs, analytic, 5e-3, "LIGGGHTS vs analytic");
      expectWithin(mine, analytic, 5e-3, "demsph vs analytic");
      EXPECT_NEAR(mine.rebound / v, e, 5e-3);
      // The paper's model at the damping that gives e at this speed, against its oracle.
      const double c = e == 1.0 ? 0.0 : paperDampingFor(e, v);
      const Collision paper = runDemsph(collisionCase(e, v, c));
      const analytic::CollisionResult paperOracle =
          analytic::collide(mStar(), v, analytic::generalizedHertzSphereForce(Estar(), kR, kR, c));
      expectWithin(paper, paperOracle, 5e-3, "paper model vs its oracle");
      auto row = [&](const char* q, double a, double l, double d, double p, double po) {
        std::cout << "| " << e << " | " << v << " | " << q << " | " << a << " | " << l << " | " << d << " | "
                  << p << " (" << c << ") | " << po << " |\n";
      };
      row("contact time [us]", 1e6 * analytic.contactTime, 1e6 * theirs.contactTime, 1e6 * mine.contactTime,
          1e6 * paper.contactTime, 1e6 * paperOracle.contactTime);
      row("peak force [N]", analytic.peakForce, theirs.peakForce, mine.peakForce, paper.peakForce,
          paperOracle.peakForce);
      row("rebound [m/s]", analytic.reboundSpeed, theirs.rebound, mine.rebound, paper.rebound,
          paperOracle.reboundSpeed);
    }
}

}  // namespace
}  // namespace demsph
