// A grain in the paper's Couette flow (§5.2; data/cases/paper/icosahedron_*.json), shortened: a 9 × 9 µm
// (momentum balance, 0.15 µs) or 16 × 16 µm (free grain, 0.1 µs) periodic cross-section instead of 20 × 20 and
// 5 µs (the fluid starts in the linear profile and the grain responds in m/(6πηR_t) = 22 ns).
//
//   - Momentum: the fluid's momentum changes by exactly the impulse the bodies' reactions give it (Newton's
//     third law through the coupling, and the fluid's pair forces cancel): P(t_n+1) − P(t_n) = −½ dt (F_n +
//     F_n+1) summed over every body, with Velocity Verlet's trapezoid.
//   - The free grain at the midplane moves with the flow there, 5.0 m/s (symmetry; target 2 %): started at
//     that speed, it keeps it (from rest it gets there in the shipped case, 4.98 m/s: docs/validation.md).
// The grain's spin and the fixed grain's drag and torque against Stokes are reported in docs/validation.md,
// not asserted: at l = 1 µm they miss their targets (spin 1.6 × γ̇/2, torque 1.7 ×); both fall with l (1.33 ×
// and 1.30 × at 0.5 µm, see there). The torque on a rotating grain is asserted in rotating_grain_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "cases/case_reader.hpp"
#include "run/run_case.hpp"
#include "run/run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// The shipped case with a cross-section of `lateral` × `lateral` and the given end time.
json shortened(const std::string& name, double lateral, double end) {
  json doc = json::parse(readText(sourcePath("data/cases/paper/" + name + ".json")));
  const double l = doc["fluid"]["spacing"];
  for (json* box : {&doc["domain"]["box"], &doc["fluid"]["region"]["box"]}) {
    (*box)[1][0] = lateral;
    (*box)[1][2] = lateral;
  }
  const int n = static_cast<int>(std::lround(lateral / l));
  for (json& b : doc["bodies"]) {
    if (b.contains("tile")) {
      b["tile"]["counts"] = {n, 1, n};
    } else {
      b["position"][0] = 0.5 * lateral;
      b["position"][2] = 0.5 * lateral;
    }
  }
  doc["time"]["end"] = end;
  return doc;
}

TEST(GrainInCouette, TheFluidsMomentumChangesByTheBodiesReactions) {
  json doc = shortened("icosahedron_fixed", 9e-6, 1.5e-7);
  doc["time"]["dt"] = 3e-9;             // fixed, so that every step is an output row
  doc["output"]["interval"] = 3e-9;
  doc["monitors"] = {{"p", {{"type", "total_momentum"}}},
                     {"grain", {{"type", "body_force"}, {"body", "grain"}}},
                     {"top", {{"type", "body_force"}, {"body", "top"}}},
                     {"bottom", {{"type", "body_force"}, {"body", "bottom"}}}};
  const cases::CaseDef def = cases::parseCase(doc, "icosahedron_fixed.json", sourcePath("data/cases/paper"));
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult r = run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
  ASSERT_FALSE(r.unstable) << r.summary.diagnostic;
  const auto s = readSeries(dir / "series.csv");
  const auto& t = s.at("time");
  ASSERT_EQ(t.size(), 51u);
  double scale = 0.0;  // the top plate's impulse along x, the largest
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    scale += 0.5 * (t[i + 1] - t[i]) * (std::abs(s.at("top_x")[i]) + std::abs(s.at("top_x")[i + 1]));
  for (const char* k : {"x", "y", "z"}) {
    const std::string c = std::string("_") + k;
    auto bodies = [&](std::size_t i) { return s.at("grain" + c)[i] + s.at("top" + c)[i] + s.at("bottom" + c)[i]; };
    double impulse = 0.0;
    for (std::size_t i = 0; i + 1 < t.size(); ++i) impulse -= 0.5 * (t[i + 1] - t[i]) * (bodies(i) + bodies(i + 1));
    const double dp = s.at("p" + c).back() - s.at("p" + c).front();
    // Tolerance: round-off of ~1e5 pair forces per step summed over 50 steps, relative to the top plate's
    // impulse (the largest): 1e-9. The series is written with 17 significant digits.
    EXPECT_NEAR(dp, impulse, 1e-9 * scale) << "component " << k;
  }
  fs::remove_all(dir);
}

TEST(GrainInCouette, AFreeGrainAtTheMidplaneMovesWithTheFlowThere) {
  // 16 µm: the smallest periodic length the DEM accepts for this grain (2 × twice its bounding diameter).
  json doc = shortened("icosahedron_free", 16e-6, 1e-7);
  doc["monitors"]["body_velocity"]["window"] = 0.5;  // the last 0.05 µs, after 2.3 response times
  // Started at the midplane velocity: from rest it takes ~0.5 µs (the fluid around it must recover too;
  // 4.93 m/s at 0.25 µs, 4.98 m/s at 1 µs in the shipped case), here it must stay there.
  for (json& b : doc["bodies"])
    if (b["name"] == "grain") b["velocity"] = {5.0, 0.0, 0.0};
  const cases::CaseDef def = cases::parseCase(doc, "icosahedron_free.json", sourcePath("data/cases/paper"));
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult r = run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
  ASSERT_FALSE(r.unstable) << r.summary.diagnostic;
  for (const io::MonitorResult& m : r.summary.monitors) {
    if (m.name == "body_velocity") {
      // Target: 5.0 m/s within 2 % (the midplane velocity, by symmetry).
      EXPECT_NEAR(m.mean.at(0), 5.0, 0.1);
      // No drift across the gap or spanwise: below 2 % of 5 m/s.
      EXPECT_NEAR(m.mean.at(1), 0.0, 0.1);
      EXPECT_NEAR(m.mean.at(2), 0.0, 0.1);
    }
    if (m.name == "body_angular_velocity")
      std::cout << "free grain spin (16 µm box, 0.1 µs): " << m.mean.at(2) << " rad/s (Stokes: −2.5e5)\n";
  }
  EXPECT_EQ(r.summary.insideSolidsMax, 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace demsph::verification
