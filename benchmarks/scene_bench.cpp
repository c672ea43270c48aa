// "Model only what a scene requires" (issue 7): a fluid-only scene, a DEM-only scene and a coupled scene, each
// fluid-only and DEM-only one run twice, through its own path (runModel or runDem, as run::runCase picks) and through
// the full coupled path with the absent physics empty (verification/run/scene_paths.hpp: runCoupled with no
// bodies, or with a fluid of no particles). Counters:
//   steps               steps of one run
//   particle_steps/s    (fluid particles + bodies) × steps / wall time
//   peak_heap_bytes     the most heap one run held above what was live before it (alloc_counter.hpp)
//   allocations         operator new calls in one run
// Compare the two paths of a scene within one benchmark run (the machines are shared: ratios, not times).
//
//   build/bin/demsph_bench_scene --benchmark_out=benchmarks/results/scene.json --benchmark_out_format=json
#include <benchmark/benchmark.h>

#include <filesystem>
#include <functional>
#include <sstream>
#include <string>

#include "cases/case_reader.hpp"
#include "run/alloc_counter.hpp"
#include "run/scene_paths.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using demsph::run::RunResult;

void registerScene(const std::string& name, std::function<RunResult(const demsph::run::RunOptions&)> run) {
  benchmark::RegisterBenchmark(("BM_Scene/" + name).c_str(), [run](benchmark::State& state) {
    const fs::path dir = fs::temp_directory_path() / ("demsph_bench_scene_" + std::to_string(::getpid()));
    std::ostringstream log;
    const demsph::run::RunOptions options{dir, true, 1e9, &log};
    RunResult r;
    demsph::verification::HeapStats heap;
    for (auto _ : state) heap = demsph::verification::measureHeap([&] { r = run(options); });
    if (r.unstable) state.SkipWithError(("unstable: " + r.summary.diagnostic).c_str());
    const double items = double(r.summary.fluidParticles + r.summary.bodies) * double(r.summary.steps);
    state.counters["steps"] = double(r.summary.steps);
    state.counters["particle_steps/s"] = benchmark::Counter(items, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["peak_heap_bytes"] = double(heap.peak);
    state.counters["allocations"] = double(heap.allocations);
    fs::remove_all(dir);
  })->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  namespace run = demsph::run;
  namespace bench = demsph::verification;
  const auto parse = [](const json& doc, const char* file) { return demsph::cases::parseCase(doc, file, "."); };
  const run::FluidScene fluid = run::buildFluidScene(parse(bench::fluidSceneDoc(), "shear_wave.json"));
  const run::CoupledScene fluidCoupled = bench::fluidAsCoupled(parse(bench::fluidSceneDoc(), "shear_wave.json"));
  const run::DemScene dem = run::buildDemScene(parse(bench::demSceneDoc(), "hertz_impact.json"));
  const run::CoupledScene demCoupled = bench::demAsCoupled(bench::demSceneDoc(), "hertz_impact.json");
  const run::CoupledScene coupled = run::buildCoupledScene(parse(bench::coupledSceneDoc(), "couette_s10_l1.json"));
  registerScene("fluid/own_path", [&](const run::RunOptions& o) { return bench::runOwnPath(fluid, o); });
  registerScene("fluid/coupled_path", [&](const run::RunOptions& o) { return bench::runCoupledPath(fluidCoupled, o); });
  registerScene("dem/own_path", [&](const run::RunOptions& o) { return bench::runOwnPath(dem, o); });
  registerScene("dem/coupled_path", [&](const run::RunOptions& o) { return bench::runCoupledPath(demCoupled, o); });
  registerScene("coupled/own_path", [&](const run::RunOptions& o) { return bench::runCoupledPath(coupled, o); });
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
