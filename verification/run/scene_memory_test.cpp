// "Model only what a scene requires" (issue 7), the deterministic half: a fluid-only and a DEM-only scene run
// through their own path (runModel, runDem) and through the full coupled path with the absent physics empty
// (scene_paths.hpp). The two paths must take the same steps to the same results (so the comparison is fair:
// the empty parts change nothing), and the own path must hold less heap at its peak (alloc_counter.cpp counts
// every operator new of this executable). Heap is deterministic, so it is asserted here; time is not (shared
// machines), and is measured side by side in benchmarks/scene_bench.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "run/alloc_counter.hpp"
#include "run/scene_paths.hpp"
#include "run_test_support.hpp"
#include "sph/parallel.hpp"

namespace demsph::verification {
namespace {

namespace fs = std::filesystem;

struct Measured {
  run::RunResult result;
  HeapStats heap;
};

/// One thread: the loops' per-thread scratch and the order of allocations on different threads would make the
/// peak depend on the thread count and the schedule.
template <class F>
Measured measure(F&& run) {
  const sph::ScopedThreads serial(1);
  const fs::path dir = freshDir(std::to_string(heapStats().allocations));
  std::ostringstream log;
  const run::RunOptions options{dir, true, 1e9, &log};
  Measured m;
  m.heap = measureHeap([&] { m.result = run(options); });
  fs::remove_all(dir);
  return m;
}

/// Same steps, same simulated time, every monitor's final values equal to round-off (the same arithmetic in
/// the same order: 1e-12 relative to the larger magnitude, measured 0).
void expectSameRun(const run::RunResult& own, const run::RunResult& coupled) {
  ASSERT_FALSE(own.unstable) << own.summary.diagnostic;
  ASSERT_FALSE(coupled.unstable) << coupled.summary.diagnostic;
  EXPECT_EQ(own.summary.steps, coupled.summary.steps);
  EXPECT_EQ(own.summary.simTime, coupled.summary.simTime);
  for (const io::MonitorResult& a : own.summary.monitors) {
    for (const io::MonitorResult& b : coupled.summary.monitors) {
      if (a.name != b.name || a.name == "energy") continue;  // kinetic_energy: the bodies' vs the fluid's
      ASSERT_EQ(a.final.size(), b.final.size()) << a.name;
      for (std::size_t k = 0; k < a.final.size(); ++k)
        EXPECT_NEAR(a.final[k], b.final[k],
                    1e-12 * std::max(std::abs(a.final[k]), std::abs(b.final[k])) + 1e-300)
            << a.name << "[" << k << "]";
    }
  }
}

TEST(SceneMemory, AFluidOnlySceneHoldsLessHeapOnItsOwnPathThanThroughTheCoupledPath) {
  const cases::CaseDef def = cases::parseCase(fluidSceneDoc(), "shear_wave.json", ".");
  const run::FluidScene scene = run::buildFluidScene(def);
  const run::CoupledScene coupled = fluidAsCoupled(def);
  const Measured own = measure([&](const run::RunOptions& o) { return runOwnPath(scene, o); });
  const Measured full = measure([&](const run::RunOptions& o) { return runCoupledPath(coupled, o); });
  expectSameRun(own.result, full.result);
  std::cout << "fluid-only scene: peak heap " << own.heap.peak << " B on its own path, " << full.heap.peak
            << " B through the coupled path\n";
  EXPECT_LT(own.heap.peak, full.heap.peak);
  // A lower bound that does not depend on the code: the state, x v a (3 × 24 B) and ρ dρ/dt p (3 × 8 B) per
  // particle, is held at least once.
  EXPECT_GE(own.heap.peak, 96 * scene.initial.size());
}

TEST(SceneMemory, ADemOnlySceneHoldsLessHeapOnItsOwnPathThanThroughTheCoupledPath) {
  const run::DemScene scene = run::buildDemScene(cases::parseCase(demSceneDoc(), "hertz_impact.json", "."));
  const run::CoupledScene coupled = demAsCoupled(demSceneDoc(), "hertz_impact.json");
  ASSERT_EQ(coupled.fluid.initial.size(), 0u);
  // The overlap's thread_local workspace (geometry/overlap.hpp) is made by a thread's first overlap and kept
  // for the process: a warm-up run makes it, so that neither measured run pays for it and their order does
  // not matter (without it the path measured first carried it: 1.25 MB against 0.60 MB, 2026-12-22).
  (void)measure([&](const run::RunOptions& o) { return runOwnPath(scene, o); });
  const Measured own = measure([&](const run::RunOptions& o) { return runOwnPath(scene, o); });
  const Measured full = measure([&](const run::RunOptions& o) { return runCoupledPath(coupled, o); });
  expectSameRun(own.result, full.result);
  std::cout << "DEM-only scene: peak heap " << own.heap.peak << " B on its own path, " << full.heap.peak
            << " B through the coupled path\n";
  EXPECT_LT(own.heap.peak, full.heap.peak);
}

}  // namespace
}  // namespace demsph::verification
