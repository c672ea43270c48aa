// The live cross-check (issue 6, docs/cross-check.md): the cases of data/cases/liggghts (Couette, Poiseuille
// between boundary-particle walls) exported to LIGGGHTS decks, run by LIGGGHTS 3.8 and by demsph, the same
// numbers compared. Labels `liggghts` and `paper` (per case about 45 s of CPU for LIGGGHTS, 25 s for demsph);
// skipped when `liggghts` is not on PATH.
//
// Compared over the same window, the last 20 % of the run (the monitors' window; LIGGGHTS' averages of
// deck.outputEvery steps whose end lies in it): the force on each wall and every bin of the velocity profile
// (the targets, 2 % and 1 % of the wall speed, are met by far: measured forces to 8e-5, profile to
// 3e-4 m/s; asserted to a few times that, each test with its numbers), the density range within 1 kg/m³.
// Also LIGGGHTS' own numbers against those recorded in data/reference/liggghts_<case>.json, which the tests
// that do not run LIGGGHTS compare with: so the record stays what LIGGGHTS gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "cases/case_reader.hpp"
#include "liggghts/liggghts_process.hpp"
#include "reference_data.hpp"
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

/// One case run by both codes: LIGGGHTS' output folder and deck, demsph's monitor means and final values.
struct BothRuns {
  fs::path liggghtsDir;
  cases::LiggghtsDeck deck;
  long long fromStep = 0;  ///< the last 20 % of the steps
  std::map<std::string, std::vector<double>> mean, final;
};

BothRuns runBoth(const fs::path& liggghts, const std::string& caseName) {
  const cases::CaseDef def =
      cases::readCase(verification::sourcePath("data/cases/liggghts/" + caseName + ".json"));
  BothRuns both;
  both.liggghtsDir = exportAndRun(liggghts, def, "cross_check_" + caseName, both.deck);
  both.fromStep = both.deck.steps - both.deck.steps / 5;
  const fs::path dir = verification::freshDir();
  std::ostringstream log;
  const run::RunResult r = run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
  EXPECT_FALSE(r.unstable) << r.summary.diagnostic;
  for (const io::MonitorResult& m : r.summary.monitors) {
    both.mean[m.name] = m.mean;
    both.final[m.name] = m.final;
  }
  fs::remove_all(dir);
  return both;
}

/// Each wall's force, x component, within `tolerance` relative; every profile bin within `binTolerance` m/s.
void expectSameForcesAndProfile(const BothRuns& both, double tolerance, double binTolerance) {
  for (const char* wall : {"lower", "upper"}) {
    const double theirs =
        meanAfter(rows(both.liggghtsDir / (std::string("wall_force_") + wall + ".txt")), both.fromStep, 1);
    const double mine = both.mean.at(std::string(wall) + "_force").at(0);
    std::cout << wall << " wall force x: LIGGGHTS " << theirs << " N, demsph " << mine
              << " N, ratio − 1 = " << mine / theirs - 1.0 << "\n";
    EXPECT_NEAR(mine / theirs, 1.0, tolerance) << wall;
  }
  const std::vector<double> theirs =
      profileAfter(rows(both.liggghtsDir / "velocity_profile_velocity_profile.txt"), both.fromStep);
  const std::vector<double>& mine = both.mean.at("velocity_profile");
  ASSERT_EQ(theirs.size(), mine.size());
  for (std::size_t b = 0; b < mine.size(); ++b) {
    std::cout << "bin " << b << ": LIGGGHTS " << theirs[b] << " m/s, demsph " << mine[b]
              << " m/s, difference " << mine[b] - theirs[b] << " m/s\n";
    EXPECT_NEAR(mine[b], theirs[b], binTolerance) << "bin " << b;
  }
}

/// LIGGGHTS' wall forces and profile against data/reference/`reference`.json. The record has the 6
/// significant digits this test prints (5e-6 relative); another build of LIGGGHTS 3.8 may round differently
/// over thousands of steps: 1e-3 relative on the forces, 1e-3 m/s on every bin (the comparison with demsph
/// allows 2 % and 0.025 … 0.05 m/s).
void expectTheRecordedReference(const BothRuns& both, const std::string& reference) {
  for (const char* wall : {"lower", "upper"}) {
    const double theirs =
        meanAfter(rows(both.liggghtsDir / (std::string("wall_force_") + wall + ".txt")), both.fromStep, 1);
    const double recorded = verification::referenceValue(reference, std::string(wall) + "_wall_force_x", "N");
    EXPECT_NEAR(theirs / recorded, 1.0, 1e-3)
        << wall << ": LIGGGHTS gives " << theirs << " N, " << reference << " records " << recorded << " N";
  }
  const std::vector<double> theirs =
      profileAfter(rows(both.liggghtsDir / "velocity_profile_velocity_profile.txt"), both.fromStep);
  const std::vector<double> recorded = verification::referenceArray(reference, "velocity_profile_x", "m/s");
  ASSERT_EQ(theirs.size(), recorded.size());
  for (std::size_t b = 0; b < recorded.size(); ++b) EXPECT_NEAR(theirs[b], recorded[b], 1e-3) << "bin " << b;
}

TEST(LiggghtsCrossCheck, CouetteBetweenBoundaryParticleWallsGivesLiggghtsNumbers) {
  const fs::path liggghts = findLiggghts();
  if (liggghts.empty()) GTEST_SKIP() << "liggghts is not on PATH: the cross-check was not run";
  const BothRuns both = runBoth(liggghts, "couette_boundary_particles");
  ASSERT_EQ(both.deck.steps, 5000);
  // The targets are 2 % on the forces and 1 % of the 5 m/s wall speed on the bins; the two codes
  // agree far better. Measured (LIGGGHTS 3.8, Debian's build): the wall forces to 8.1e-5 and 7.3e-5 relative,
  // the bins to 3.1e-4 m/s at most (the difference grows towards the moving wall: 2e-5 m/s in bin 0).
  // Tolerances about 4 × and 3 × that: 3e-4 relative and 1e-3 m/s (they were 250 × and 160 ×: a change of a
  // wall term by 1 % went unseen).
  expectSameForcesAndProfile(both, 3e-4, 1e-3);
  // The fluid's density range at the end against LIGGGHTS' thermo columns c_rho_min, c_rho_max (5th and 6th)
  // of its last step, the line before "Loop time of".
  const std::string llog = readFile(both.liggghtsDir / "log.liggghts");
  const std::size_t loop = llog.find("Loop time of");
  ASSERT_NE(loop, std::string::npos);
  const std::size_t lineStart = llog.rfind('\n', loop - 2) + 1;
  std::istringstream last(llog.substr(lineStart, loop - lineStart));
  std::vector<double> thermo;
  for (double x; last >> x;) thermo.push_back(x);
  ASSERT_GE(thermo.size(), 6u) << llog.substr(lineStart, loop - lineStart);
  ASSERT_EQ(thermo[0], 5000.0);
  EXPECT_NEAR(both.final.at("density").at(0), thermo[4], 1.0);
  EXPECT_NEAR(both.final.at("density").at(1), thermo[5], 1.0);
  expectTheRecordedReference(both, "liggghts_couette_boundary_particles");
  // The record's density range has 2 decimals; 0.05 kg/m³ for another LIGGGHTS build (as the forces).
  const std::string ref = "liggghts_couette_boundary_particles";
  EXPECT_NEAR(thermo[4], verification::referenceValue(ref, "final_density_min", "kg/m^3"), 0.05);
  EXPECT_NEAR(thermo[5], verification::referenceValue(ref, "final_density_max", "kg/m^3"), 0.05);
  fs::remove_all(both.liggghtsDir);
}

// Poiseuille (the deck poiseuille.in, both walls fixed, g = 1.59292e7 m/s² on the fluid, α = 12): the
// centreline bin (y = 5 µm), every bin and the wall forces against LIGGGHTS' (the targets 1 %, 1 % of
// the centreline speed and 2 %, met by far). Measured (LIGGGHTS 3.8, Debian's build): centreline 7.2e-6
// relative, every bin within 4.0e-5 m/s, both wall forces 2.3e-6 relative. Tolerances about 4–5 × that:
// 3e-5, 2e-4 m/s, 1e-5 (they were 1400 ×, 600 × and 9000 ×). And each wall carries half the fluid's weight,
// N m g / 2 = 1.62e-5 N (momentum balance of the steady flow, an independent value; 2 %).
TEST(LiggghtsCrossCheck, PoiseuilleBetweenFixedWallsGivesLiggghtsCentreline) {
  const fs::path liggghts = findLiggghts();
  if (liggghts.empty()) GTEST_SKIP() << "liggghts is not on PATH: the cross-check was not run";
  const BothRuns both = runBoth(liggghts, "poiseuille_boundary_particles");
  expectSameForcesAndProfile(both, 1e-5, 2e-4);
  const std::vector<double> theirs =
      profileAfter(rows(both.liggghtsDir / "velocity_profile_velocity_profile.txt"), both.fromStep);
  ASSERT_EQ(theirs.size(), 9u);
  EXPECT_NEAR(both.mean.at("velocity_profile").at(4) / theirs[4], 1.0, 3e-5);
  const double halfWeight = 0.5 * 1800 * 1130e-18 * 1.59292e7;
  EXPECT_NEAR(both.mean.at("lower_force").at(0) / halfWeight, 1.0, 0.02);
  expectTheRecordedReference(both, "liggghts_poiseuille_boundary_particles");
  fs::remove_all(both.liggghtsDir);
}

}  // namespace
}  // namespace demsph
