// The live cross-check (issue 6, docs/cross-check.md): data/cases/liggghts/couette_boundary_particles.json
// exported to a LIGGGHTS deck, run by LIGGGHTS 3.8 and by demsph, the same numbers compared. Labels `liggghts`
// and `paper` (about 45 s of CPU for LIGGGHTS, 25 s for demsph); skipped when `liggghts` is not on PATH.
//
// Compared over the same window, the last 20 % of the run (the monitors' window; LIGGGHTS' averages of
// deck.outputEvery steps whose end lies in it): the force on each wall within 2 % (issue 6), every bin of the
// velocity profile within 1 % of the wall speed (issue 6), the density range within 1 kg/m³. Measured:
// forces to 8e-5, profile to 2e-4 m/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "cases/case_reader.hpp"
#include "liggghts/liggghts_process.hpp"
#include "run/run_case.hpp"
#include "run/run_test_support.hpp"

namespace demsph {
namespace {

/// Mean of column `column` over the rows whose step (column 0) is above `fromStep`.
double meanAfter(const std::vector<std::vector<std::string>>& rows, long long fromStep, std::size_t column) {
  double sum = 0.0;
  int n = 0;
  for (const auto& r : rows)
    if (r.size() > column && std::stoll(r[0]) > fromStep) sum += std::stod(r[column]), ++n;
  EXPECT_GT(n, 0);
  return n > 0 ? sum / n : 0.0;
}

/// LIGGGHTS' ave/spatial profile: blocks of a line "step nbins" and nbins lines "bin coord count value"; the
/// mean value per bin holding fluid (count > 0), in bin order, over the blocks whose step is above fromStep.
std::vector<double> profileAfter(const std::vector<std::vector<std::string>>& rows, long long fromStep) {
  std::map<int, std::pair<double, int>> bins;
  long long step = -1;
  for (const auto& r : rows) {
    if (r.size() == 2) {
      step = std::stoll(r[0]);
      continue;
    }
    if (r.size() < 4 || step <= fromStep || !(std::stod(r[2]) > 0.0)) continue;
    auto& b = bins[std::stoi(r[0])];
    b.first += std::stod(r[3]);
    ++b.second;
  }
  std::vector<double> out;
  for (const auto& [index, b] : bins) out.push_back(b.first / b.second);
  return out;
}

TEST(LiggghtsCrossCheck, CouetteBetweenBoundaryParticleWallsGivesLiggghtsNumbers) {
  const fs::path liggghts = findLiggghts();
  if (liggghts.empty()) GTEST_SKIP() << "liggghts is not on PATH: the cross-check was not run";
  const cases::CaseDef def =
      cases::readCase(verification::sourcePath("data/cases/liggghts/couette_boundary_particles.json"));
  cases::LiggghtsDeck deck;
  const fs::path ldir = exportAndRun(liggghts, def, "cross_check_couette", deck);
  ASSERT_EQ(deck.steps, 5000);
  const long long from = deck.steps - deck.steps / 5;  // the last 20 %

  const fs::path ddir = verification::freshDir();
  std::ostringstream log;
  const run::RunResult r = run::runCase(def, run::RunOptions{ddir, true, 2.0, &log});
  ASSERT_FALSE(r.unstable) << r.summary.diagnostic;
  std::map<std::string, std::vector<double>> ours, oursFinal;
  for (const io::MonitorResult& m : r.summary.monitors) {
    ours[m.name] = m.mean;
    oursFinal[m.name] = m.final;
  }

  for (const char* wall : {"lower", "upper"}) {
    const auto rows = demsph::rows(ldir / (std::string("wall_force_") + wall + ".txt"));
    const double theirs = meanAfter(rows, from, 1);
    const double mine = ours.at(std::string(wall) + "_force").at(0);
    std::cout << wall << " wall force x: LIGGGHTS " << theirs << " N, demsph " << mine << " N\n";
    EXPECT_NEAR(mine / theirs, 1.0, 0.02) << wall;
  }
  const std::vector<double> theirs = profileAfter(demsph::rows(ldir / "velocity_profile_velocity_profile.txt"), from);
  const std::vector<double>& mine = ours.at("velocity_profile");
  ASSERT_EQ(theirs.size(), mine.size());
  for (std::size_t b = 0; b < mine.size(); ++b) EXPECT_NEAR(mine[b], theirs[b], 0.05) << "bin " << b;
  // The fluid's density range at the end against LIGGGHTS' thermo columns c_rho_min, c_rho_max (5th and 6th)
  // of its last step, the line before "Loop time of".
  const std::string llog = readFile(ldir / "log.liggghts");
  const std::size_t loop = llog.find("Loop time of");
  ASSERT_NE(loop, std::string::npos);
  const std::size_t lineStart = llog.rfind('\n', loop - 2) + 1;
  std::istringstream last(llog.substr(lineStart, loop - lineStart));
  std::vector<double> thermo;
  for (double x; last >> x;) thermo.push_back(x);
  ASSERT_GE(thermo.size(), 6u) << llog.substr(lineStart, loop - lineStart);
  ASSERT_EQ(thermo[0], 5000.0);
  EXPECT_NEAR(oursFinal.at("density").at(0), thermo[4], 1.0);
  EXPECT_NEAR(oursFinal.at("density").at(1), thermo[5], 1.0);
  fs::remove_all(ddir);
  fs::remove_all(ldir);
}

}  // namespace
}  // namespace demsph
