// A grain spinning in fluid at rest (data/cases/coupled/rotating_icosahedron.json): the torque on a rotating
// body, which the paper's coupling gets 2/3 of (kernels/coupling/coupling_torque.hpp, docs/coupling.md).
//
//   - The symmetric-stress term is a torque and nothing else: with the body's motion prescribed the fluid
//     evolves identically under "morris" and "symmetric_stress", so the two runs' forces agree to the digits
//     written and their torques differ by exactly −2 η V Ω, V the icosahedron's volume (closed form).
//   - With it the torque is Stokes' −8πηR_r³Ω (R_r the icosahedron's rotational resistance radius; label
//     `long`: 8000 particles, 1 µs).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "cases/case_reader.hpp"
#include "run/run_case.hpp"
#include "run/run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json shipped() {
  return json::parse(readText(sourcePath("data/cases/coupled/rotating_icosahedron.json")));
}

/// The shipped case's η [Pa s], the grain's spin about z [rad/s] and its circumradius [m].
struct Constants {
  double eta, omega, circumradius;
};
Constants constantsOf(const json& doc) {
  const json& grain = doc["bodies"][0];
  return {doc["fluid"]["viscosity"].get<double>(), grain["motion"]["angular_velocity"][2].get<double>(),
          grain["shape"]["circumradius"].get<double>()};
}

/// Runs `doc` into a fresh folder: the series and the summary's monitors.
struct RunOutcome {
  std::map<std::string, std::vector<double>> series;
  run::RunResult result;
};
RunOutcome runDoc(const json& doc) {
  const cases::CaseDef def =
      cases::parseCase(doc, "rotating_icosahedron.json", sourcePath("data/cases/coupled"));
  const fs::path dir = freshDir();
  std::ostringstream log;
  RunOutcome r{{}, run::runCase(def, run::RunOptions{dir, true, 2.0, &log})};
  if (!r.result.unstable) r.series = readSeries(dir / "series.csv");
  fs::remove_all(dir);
  return r;
}

TEST(RotatingGrain, TheSymmetricStressTermIsMinusTwoEtaVOmegaOnTheTorqueAlone) {
  json doc = shipped();
  doc["fluid"]["spacing"] = 2e-6;  // 1000 particles: the identity does not need resolution
  doc["time"] = {{"end", 1e-7}, {"dt", 2e-9}};
  doc["output"]["interval"] = 2e-9;  // every step a row
  doc["model"]["coupling_torque"] = "morris";
  const RunOutcome morris = runDoc(doc);
  doc["model"]["coupling_torque"] = "symmetric_stress";
  const RunOutcome symmetric = runDoc(doc);
  ASSERT_FALSE(morris.result.unstable) << morris.result.summary.diagnostic;
  ASSERT_FALSE(symmetric.result.unstable) << symmetric.result.summary.diagnostic;
  const Constants c = constantsOf(doc);
  // The regular icosahedron of circumradius R: edge a = 4R / sqrt(10 + 2 sqrt 5), V = (5/12)(3 + sqrt 5) a³.
  const double a = 4.0 * c.circumradius / std::sqrt(10.0 + 2.0 * std::sqrt(5.0));
  const double volume = 5.0 / 12.0 * (3.0 + std::sqrt(5.0)) * a * a * a;
  const double term = -2.0 * c.eta * volume * c.omega;  // about z
  const auto& tz = symmetric.series.at("body_torque_z");
  ASSERT_EQ(tz.size(), 51u);
  for (std::size_t i = 0; i < tz.size(); ++i) {
    // Tolerance: the series' 17 significant digits of torques of ~3e-12 N m, against a term of 9.1e-13 N m.
    EXPECT_NEAR(tz[i] - morris.series.at("body_torque_z")[i], term, 1e-9 * std::abs(term)) << "row " << i;
    for (const char* k : {"body_force_x", "body_force_y", "body_force_z"})
      EXPECT_EQ(symmetric.series.at(k)[i], morris.series.at(k)[i])
          << k << ", row " << i;  // no force: the same fluid
    // Ω is along z; its x and y parts are the round-off of ω = I⁻¹L (~1e-16 Ω), and so the term's there.
    for (const char* k : {"body_torque_x", "body_torque_y"})
      EXPECT_NEAR(symmetric.series.at(k)[i], morris.series.at(k)[i], 1e-12 * std::abs(term))
          << k << ", row " << i;
  }
  EXPECT_EQ(symmetric.result.summary.couplingTorque, "symmetric_stress");
  EXPECT_EQ(morris.result.summary.couplingTorque, "morris");
}

TEST(RotatingGrain, ItsTorqueIsStokesTorque) {
  const json doc = shipped();
  const RunOutcome r = runDoc(doc);
  ASSERT_FALSE(r.result.unstable) << r.result.summary.diagnostic;
  const Constants c = constantsOf(doc);
  // The icosahedron's rotational resistance radius, 0.8649 of its circumradius (method.md §5: 1.7298 µm at 2
  // µm).
  const double rr = 0.8649 * c.circumradius;
  const double stokes = -8.0 * std::numbers::pi * c.eta * rr * rr * rr * c.omega;
  for (const io::MonitorResult& m : r.result.summary.monitors) {
    if (m.name != "body_torque") continue;
    // Target: Stokes within 5 % at R_r/l = 1.7 (measured −4.2 %; −2.7 % at l = 0.5 µm; the paper's coupling,
    // "morris": −35 %). The periodic images change the reference by O((R/L)³) ~ 1e-3, R_r by ~1 %.
    EXPECT_NEAR(m.mean.at(2) / stokes, 1.0, 0.05);
    EXPECT_NEAR(m.mean.at(0), 0.0, 1e-3 * std::abs(stokes));  // no torque across the spin axis
    EXPECT_NEAR(m.mean.at(1), 0.0, 1e-3 * std::abs(stokes));
    std::cout << "rotating icosahedron, l = 1 um: torque / Stokes = " << m.mean.at(2) / stokes << "\n";
  }
  EXPECT_EQ(r.result.summary.insideSolidsMax, 0u);
}

}  // namespace
}  // namespace demsph::verification
