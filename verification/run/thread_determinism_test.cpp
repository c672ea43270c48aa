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
// And one pinned hash per scalar type (double, float): the coupled case's final state (every particle's
// position and velocity, every body's vertices and their velocities) must give the same bits as when the hash
// was pinned, on one thread and on two (see kPinnedStateHash for when and how to re-pin).
#include <gtest/gtest.h>

#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cases/json_reader.hpp"
#include "run/mini_xml.hpp"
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

/// FNV-1a over the bit patterns of every floating-point number of a VTK file's data arrays (Float64 read as
/// double, Float32 as float: the writer's shortest round-trip decimals give back every bit), in file order,
/// each array's name hashed before its numbers. A 0 is returned (and a failure recorded) if a number does
/// not parse.
std::uint64_t stateBitsHash(const std::string& vtkText) {
  std::uint64_t h = 14695981039346656037ull;
  auto mix = [&](const void* bytes, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(bytes);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  };
  const XmlElement root = parseXml(vtkText);
  std::vector<const XmlElement*> stack = {&root};
  std::size_t numbers = 0;
  while (!stack.empty()) {  // depth first, in document order
    const XmlElement* e = stack.back();
    stack.pop_back();
    for (auto it = e->children.rbegin(); it != e->children.rend(); ++it) stack.push_back(&*it);
    if (e->name != "DataArray") continue;
    const auto type = e->attributes.find("type");
    if (type == e->attributes.end() || (type->second != "Float64" && type->second != "Float32")) continue;
    const std::string& name = e->attributes.count("Name") ? e->attr("Name") : type->second;
    mix(name.data(), name.size());
    const char* p = e->text.data();
    const char* end = p + e->text.size();
    while (true) {
      while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
      if (p >= end) break;
      std::from_chars_result r{};
      if (type->second == "Float64") {
        double x = 0.0;
        r = std::from_chars(p, end, x);
        mix(&x, sizeof x);
      } else {
        float x = 0.0f;
        r = std::from_chars(p, end, x);
        mix(&x, sizeof x);
      }
      if (r.ec != std::errc()) {
        ADD_FAILURE() << "not a number in DataArray " << name << ": "
                      << std::string(p, std::min(end, p + 20));
        return 0;
      }
      p = r.ptr;
      ++numbers;
    }
  }
  EXPECT_GT(numbers, 0u) << "no floating-point data array";
  return h;
}

struct Outcome {
  std::map<std::string, std::uint64_t> hashes;       ///< per output file but summary.json
  std::map<std::string, std::uint64_t> stateHashes;  ///< per VTK file: stateBitsHash
  json summary;                                      ///< without wall_seconds and threads
  std::uint32_t threads = 0;                         ///< as summary.json records them
};

Outcome runOn(int threads, const json& doc, const std::string& file, const std::string& tag) {
  const sph::ScopedThreads use(threads);
  const fs::path dir = freshDir(tag);
  std::ostringstream log;
  const run::RunResult r = run::runCase(cases::parseCase(doc, file, sourcePath("data/cases").string()),
                                        run::RunOptions{dir, true, 1e9, &log});
  EXPECT_FALSE(r.unstable) << r.summary.diagnostic;
  Outcome o;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name == "summary.json") continue;
    const std::string text = readText(e.path());
    o.hashes[name] = fnv1a(text);
    if (e.path().extension() == ".vtp") o.stateHashes[name] = stateBitsHash(text);
  }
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

json shipped(const std::string& relative) {
  return cases::loadJsonFile(sourcePath(relative));
}

TEST(Threads, AFluidRunIsTheSameOnOneAndTwoThreads) {
  json doc = shipped("data/cases/sph/shear_wave.json");
  doc["time"] = {{"end", 8e-8}};
  doc["output"] = {{"interval", 4e-8}, {"vtk", true}};
  expectSameOnOneAndTwoThreads(doc, "shear_wave.json", "fluid_000002.vtp");
}

// ---- the pinned hash of a coupled run's final state, one per scalar type
// -----------------------------------
//
// The case: the coupled run above (the paper's free icosahedron between a fixed and a moving plate, 7888
// particles, 801 bodies), 6 steps, in double and in float (model.scalar). The hash: stateBitsHash of the last
// fluid VTK file (positions, velocities, densities, pressures) combined with that of the last bodies file
// (every body's vertices and their velocities: the free grain's position, orientation and motion), in that
// order. A run on one thread and one on two must both give the pinned value.
//
// Why pinned: the thread test above only says that the two thread counts agree with each other; this one also
// says that the numbers are those of yesterday. A change of any operation's order, of a constant's rounding,
// of a kernel's or the coupling's formula, or of the state's initialisation changes the bits, and the test
// fails. That must happen only when the numerics change on purpose: a refactoring, an optimisation or a
// clean-up that is meant to leave the results alone must leave this hash alone. The build sets no -ffast-math
// and no -march (baseline x86-64 has no FMA instruction to contract a*b+c into), so every operation is one
// IEEE rounding whatever the optimisation level; the hash is that of the compiler and C library it was pinned
// with (GCC 12, glibc 2.36, Debian 12, x86-64): another one may round std::exp or std::pow differently, and
// then the hash is re-pinned for it (or the test told which platform it pins).
//
// How to re-pin (only after a deliberate change of the numerics, said in the commit message with what
// changed and by how much in the physics tests): run
//   ctest --test-dir build -R 'Threads.ACoupled' --output-on-failure
// read the measured hashes from the failure messages ("measured 0x..."), and put them in kPinnedStateHash.
// (Pinned at the commit that added this test; the double run is the coupled thread test's own run.)
struct PinnedCase {
  const char* scalar;
  std::uint64_t hash;
};
constexpr PinnedCase kPinnedStateHash[] = {{"double", 0x747d67326d76e85bull},
                                           {"float", 0xc2cb0623b137d371ull}};

std::uint64_t combined(const Outcome& o, const std::string& fluid, const std::string& bodies) {
  std::uint64_t h = 14695981039346656037ull;
  for (const std::string& f : {fluid, bodies}) {
    if (!o.stateHashes.count(f)) {
      ADD_FAILURE() << f << " not written";
      return 0;
    }
    h = (h ^ o.stateHashes.at(f)) * 1099511628211ull;
  }
  return h;
}

/// The coupled run above in the scalar `scalar`: equal on one and two threads, and its final state hashed.
std::uint64_t coupledStateHash(const std::string& scalar) {
  json doc = shipped("data/cases/paper/icosahedron_free.json");
  doc["model"]["scalar"] = scalar;
  doc["time"] = {{"end", 2e-8}};
  doc["output"] = {{"interval", 1e-8}, {"vtk", true}};
  const Outcome one = expectSameOnOneAndTwoThreads(doc, "icosahedron_free.json", "bodies_000002.vtp");
  EXPECT_EQ(one.summary["model"]["scalar"], scalar);
  return combined(one, "fluid_000002.vtp", "bodies_000002.vtp");
}

void expectPinned(const std::string& scalar, std::uint64_t measured) {
  std::uint64_t pinned = 0;
  for (const PinnedCase& c : kPinnedStateHash)
    if (c.scalar == scalar) pinned = c.hash;
  std::ostringstream hex;
  hex << "0x" << std::hex << measured;
  EXPECT_EQ(measured, pinned) << scalar << ": measured " << hex.str() << " (see kPinnedStateHash to re-pin)";
  ::testing::Test::RecordProperty("state_hash_" + scalar, hex.str());
}

TEST(Threads, ACoupledRunIsTheSameOnOneAndTwoThreadsAndHasThePinnedState) {
  expectPinned("double", coupledStateHash("double"));
}

TEST(Threads, ACoupledFloatRunIsTheSameOnOneAndTwoThreadsAndHasThePinnedState) {
  expectPinned("float", coupledStateHash("float"));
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
