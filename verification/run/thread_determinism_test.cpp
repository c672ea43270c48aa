// Threads do not change a run: a shipped case run on one thread and on two gives the same final state bit for
// bit (fluid_solver.hpp, fluid_body_coupling.hpp, dem_solver.hpp: every parallel sum is taken in an order
// that does not depend on the thread count). The state is read back from the outputs, which are written as
// the shortest decimals that read back to the same numbers (io/number_format.hpp): the last VTK files hold
// every particle's position, velocity, density and pressure, and every body's vertices and their velocities,
// and series.csv the monitors at every output time. Each file is hashed (FNV-1a, 64 bit) and the hashes of
// the two runs must agree; summary.json must agree but for wall_seconds and threads. One case of each kind:
//   fluid only   the shipped shear wave (3600 particles: 8 chunks of the pair loop), 20 steps;
//   coupled      the paper's free icosahedron between a fixed and a moving plate (7888 particles, 801
//                bodies: three body grids, the DEM's broad phase for the free grain), 6 steps;
//   dummy        the Stokes suite's settling grain with the dummy-particle coupling (its shell, the packing,
//                the mean pressure gradient), 6 steps;
//   DEM only     the shipped grain bed (18 grains on a tiled floor) until the grains land on it (24
//                contacts evaluated in parallel), 6600 steps.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cases/json_reader.hpp"
#include "run/run_case.hpp"
#include "run/run_test_support.hpp"
#include "sph/parallel.hpp"

namespace demsph::verification {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// FNV-1a over the bytes of a file's text.
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

struct Outcome {
  std::map<std::string, std::uint64_t> hashes;  ///< per output file but summary.json
  json summary;                                 ///< without wall_seconds and threads
  std::uint32_t threads = 0;                    ///< as summary.json records them
};

Outcome runOn(int threads, const json& doc, const std::string& file, const std::string& tag) {
  const sph::ScopedThreads use(threads);
  const fs::path dir = freshDir(tag);
  std::ostringstream log;
  const run::RunResult r =
      run::runCase(cases::parseCase(doc, file, sourcePath("data/cases").string()), run::RunOptions{dir, true, 1e9, &log});
  EXPECT_FALSE(r.unstable) << r.summary.diagnostic;
  Outcome o;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != "summary.json") o.hashes[e.path().filename().string()] = fnv1a(readText(e.path()));
  o.summary = json::parse(readText(dir / "summary.json"));
  o.threads = o.summary["threads"].get<std::uint32_t>();
  o.summary.erase("wall_seconds");
  o.summary.erase("threads");
  fs::remove_all(dir);
  return o;
}

/// The outcome on one thread, after checking that it equals the outcome on two.
Outcome expectSameOnOneAndTwoThreads(const json& doc, const std::string& file, const std::string& lastVtp) {
  const Outcome one = runOn(1, doc, file, "_1"), two = runOn(2, doc, file, "_2");
  EXPECT_EQ(one.threads, 1u);
  EXPECT_EQ(two.threads, 2u);
  if (!one.hashes.count(lastVtp)) {
    ADD_FAILURE() << lastVtp << " not written";
    return one;
  }
  EXPECT_TRUE(one.hashes.count("series.csv"));
  EXPECT_EQ(one.hashes, two.hashes);
  EXPECT_EQ(one.summary, two.summary);
  ::testing::Test::RecordProperty("final_state_hash", std::to_string(one.hashes.at(lastVtp)));
  return one;
}

json shipped(const std::string& relative) { return cases::loadJsonFile(sourcePath(relative)); }

TEST(Threads, AFluidRunIsTheSameOnOneAndTwoThreads) {
  json doc = shipped("data/cases/sph/shear_wave.json");
  doc["time"] = {{"end", 8e-8}};
  doc["output"] = {{"interval", 4e-8}, {"vtk", true}};
  expectSameOnOneAndTwoThreads(doc, "shear_wave.json", "fluid_000002.vtp");
}

TEST(Threads, ACoupledRunIsTheSameOnOneAndTwoThreads) {
  json doc = shipped("data/cases/paper/icosahedron_free.json");
  doc["time"] = {{"end", 2e-8}};
  doc["output"] = {{"interval", 1e-8}, {"vtk", true}};
  expectSameOnOneAndTwoThreads(doc, "icosahedron_free.json", "bodies_000002.vtp");
}

TEST(Threads, ADummyParticleRunIsTheSameOnOneAndTwoThreads) {
  // The settling grain of the Stokes suite: a free grain's shell, the packing, the mean pressure gradient.
  json doc = shipped("data/cases/stokes/settling_grain.json");
  doc["time"] = {{"end", 2e-8}};
  doc["output"] = {{"interval", 1e-8}, {"vtk", true}};
  expectSameOnOneAndTwoThreads(doc, "settling_grain.json", "fluid_000002.vtp");
}

TEST(Threads, ADemRunIsTheSameOnOneAndTwoThreads) {
  json doc = shipped("data/cases/dem/grain_bed.json");
  doc["time"] = {{"end", 0.015}};
  doc["output"] = {{"interval", 0.0075}, {"vtk", true}};
  const Outcome one = expectSameOnOneAndTwoThreads(doc, "grain_bed.json", "bodies_000002.vtp");
  EXPECT_GE(one.summary["contacts_max"].get<int>(), 10);  // the grains do reach the floor and one another
}

}  // namespace
}  // namespace demsph::verification
