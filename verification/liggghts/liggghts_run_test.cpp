// LIGGGHTS 3.8 accepts the exported decks and creates what the export says: a small Couette case (and a
// variant with a shear-wave start, gravity and the Wendland kernel) exported, run with `liggghts -in` for 2
// steps in a temporary folder; its log must report the expected atoms per group, and the wall-force and
// velocity-profile files must hold the expected rows. Skipped (GTEST_SKIP, with the reason) when `liggghts`
// is not on PATH.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cases/liggghts_export.hpp"
#include "liggghts/liggghts_cases.hpp"
#include "liggghts/liggghts_process.hpp"

namespace demsph {
namespace {

namespace fs = std::filesystem;

verification::CouetteSize tinyCouette() {
  verification::CouetteSize s;  // 10 × 4 × 10 fluid between walls of 3 layers: 400 + 300 + 300 atoms
  s.nx = 10;
  s.gap = 4;
  s.nz = 10;
  s.dt = 1e-9;
  s.end = 2e-9;       // 2 steps
  s.interval = 1e-9;  // output every step
  return s;
}

TEST(LiggghtsRun, ExportedCouetteDeckCreatesTheAtomsAndWritesTheWallForces) {
  const fs::path liggghts = findLiggghts();
  if (liggghts.empty()) GTEST_SKIP() << "liggghts is not on PATH: the exported deck was not run";
  cases::LiggghtsDeck deck;
  const fs::path dir = exportAndRun(liggghts, verification::couetteCase(tinyCouette()), "couette", deck);
  const std::string log = readFile(dir / "log.liggghts");
  expectAtomsPerGroup(deck, log);
  EXPECT_NE(log.find("Loop time of"), std::string::npos) << "the run did not complete:\n" << log;
  EXPECT_EQ(deck.steps, 2);
  for (const char* wall : {"bottom", "top"}) {
    const auto r = rows(dir / (std::string("wall_force_") + wall + ".txt"));
    // One row per output: steps 0 (an interval of one step also samples step 0), 1 and 2.
    ASSERT_EQ(r.size(), 3u) << wall;
    EXPECT_EQ(r[2][0], "2");
    ASSERT_EQ(r[2].size(), 4u);
    for (int k = 1; k <= 3; ++k) EXPECT_TRUE(std::isfinite(std::stod(r[2][k]))) << wall;
  }
  // The profile: per output (steps 0, 1, 2) a line "step nbins" and nbins bin lines; 4 + 2·3 = 10 bins, one
  // per layer.
  const auto vp = rows(dir / "velocity_profile_profile.txt");
  ASSERT_EQ(vp.size(), 3u * 11u);
  EXPECT_EQ(vp[22], (std::vector<std::string>{"2", "10"}));
  // The bins of the fluid layers (4..7 of 1..10) hold a layer of 10 × 10 fluid atoms each, the wall bins
  // none.
  for (int b = 1; b <= 10; ++b) {
    const double count = std::stod(vp[22 + b][2]);
    EXPECT_EQ(count, (b >= 4 && b <= 7) ? 100.0 : 0.0) << "bin " << b;
  }
  fs::remove_all(dir);
}

TEST(LiggghtsRun, ShearWaveGravityAndWendlandDeckRuns) {
  const fs::path liggghts = findLiggghts();
  if (liggghts.empty()) GTEST_SKIP() << "liggghts is not on PATH: the exported deck was not run";
  cases::CaseDef def = verification::couetteCase(tinyCouette());
  def.model.kernel = kernels::byName<kernels::SmoothingKernels>("wendland_c2");
  def.fluid->initialVelocity = cases::ShearWaveVelocity{0.5, 0, 1, 10e-6};
  def.gravity = cases::Vec3(0, -9.81, 0);
  cases::LiggghtsDeck deck;
  const fs::path dir = exportAndRun(liggghts, def, "shear_wave", deck);
  const std::string log = readFile(dir / "log.liggghts");
  expectAtomsPerGroup(deck, log);
  EXPECT_NE(log.find("Loop time of"), std::string::npos) << "the run did not complete:\n" << log;
  // The shear wave u_x = 0.5 sin(2π (y + 3 µm)/10 µm) over the fluid layers y = 0.5 … 3.5 µm: the profile of
  // the first output (step 0) in bin 4 (y = 0.5 µm) within 1 % of 0.5 sin(2π 0.35).
  const auto vp = rows(dir / "velocity_profile_profile.txt");
  ASSERT_GE(vp.size(), 11u);
  EXPECT_EQ(vp[0], (std::vector<std::string>{"0", "10"}));
  const double expected = 0.5 * std::sin(2.0 * M_PI * 0.35);
  EXPECT_NEAR(std::stod(vp[4][3]), expected, 0.01 * std::abs(expected));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace demsph
