// The shipped DEM cases through the command line (build/bin/demsph run CASE --out DIR), checked against
// closed forms from what the run writes (series.csv, summary.json). The values that need arithmetic (a slope
// fitted to the series) are checked here; the plain summary values of the other shipped cases are checked by
// the CMake script run_cli_check.cmake (verification/run/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "run_test_support.hpp"

#ifndef DEMSPH_EXE
#error "DEMSPH_EXE must name the demsph executable"
#endif

namespace demsph::verification {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Run `demsph run <case> --out <dir> --quiet`; its exit status.
int runCli(const fs::path& caseFile, const fs::path& dir) {
  const std::string command = std::string("\"") + DEMSPH_EXE + "\" run \"" + caseFile.string() +
                              "\" --out \"" + dir.string() + "\" --quiet";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Least-squares slope of y(t) over the samples with t >= from.
double slope(const std::vector<double>& t, const std::vector<double>& y, double from) {
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from) continue;
    n += 1;
    st += t[i];
    sy += y[i];
    stt += t[i] * t[i];
    sty += t[i] * y[i];
  }
  return (n * sty - st * sy) / (n * stt - st * st);
}

TEST(DemCli, CubeSlidesDownTheInclineAtTheCoulombAcceleration) {
  // data/cases/dem/cube_on_incline.json: θ = 35°, μ = 0.5, so a = g (sin θ − μ cos θ) = 1.6088 m/s² along x
  // once the cube slides. The fit starts at t = 0.02 s, where v ≈ 0.032 m/s = 32 v_r: the smoothed Coulomb
  // force is μ Fn s/sqrt(1 + s²), short of μ Fn by 1/(2 s²) ≤ 5e-4 of μ g cos θ, i.e. ≤ 1.2e-3 of a; the
  // normal contact (a stiff spring, undamped at these mm/s approach rates) rings at ~7 kHz, sampled every
  // 0.5 ms: its ripple on v_x (~1e-4 m/s) moves the fitted slope by a few 1e-3. Tolerance 1 % of a (measured
  // +0.19 %).
  const fs::path dir = freshDir();
  ASSERT_EQ(runCli(sourcePath("data/cases/dem/cube_on_incline.json"), dir), 0);
  const auto series = readSeries(dir / "series.csv");
  const auto& t = series.at("time");
  const auto& vx = series.at("cube_velocity_x");
  ASSERT_EQ(t.size(), 101u);
  const double theta = 35.0 * std::numbers::pi / 180.0;
  const double expected = 9.81 * (std::sin(theta) - 0.5 * std::cos(theta));
  const double measured = slope(t, vx, 0.02);
  std::cout << "cube on incline: a = " << measured << " m/s^2 (Coulomb " << expected << ", "
            << 100.0 * (measured / expected - 1.0) << " %)\n";
  EXPECT_NEAR(measured, expected, 0.01 * expected);
  // The cube stays on the slope: no velocity across it beyond the ringing (measured ≤ 2e-4 m/s, 0.2 % of the
  // final speed; a hop would be of the order of the sliding speed): 1 %.
  const auto& vz = series.at("cube_velocity_z");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= 0.02) {
      EXPECT_LE(std::abs(vz[i]), 0.01 * vx.back()) << "t = " << t[i];
    }
  }
  const json summary = json::parse(readText(dir / "summary.json"));
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_EQ(summary["model"]["normal_law"], "linear_volume");
}

}  // namespace
}  // namespace demsph::verification
