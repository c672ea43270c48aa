// "Model only what a scene requires" (issue 7): a fluid-only scene, a DEM-only scene and a coupled scene,
// each fluid-only and DEM-only one run twice, through its own path (runModel or runDem, as run::runCase
// picks) and through the full coupled path with the absent physics empty (verification/run/scene_paths.hpp:
// runCoupled with no bodies, or with a fluid of no particles). Counters:
//   steps               steps of one run
//   particle_steps/s    (fluid particles + bodies) × steps / wall time
//   peak_heap_bytes     the most heap one run held above what was live before it (alloc_counter.hpp)
//   allocations         operator new calls in one run
// Compare the two paths of a scene within one benchmark run (the machines are shared: ratios, not times).
//
// BM_CoupledVsFluid/<case>/<coupled|fluid_only>/threads:<n> (issue 17): the paper's coupled Couette and fixed
// icosahedron cut to ~150 steps, through runCoupled, and their fluid particles alone (the same particles, no
// bodies) through runModel, on 1 and 2 threads; wall time; counters fluid_particle_steps/s (wall) and /cpu_s.
// The ratio coupled / fluid_only of fluid_particle_steps/s is what a scene pays for its bodies.
//
//   build/bin/demsph_bench_scene --benchmark_out=benchmarks/results/scene.json --benchmark_out_format=json
//   build/bin/demsph_bench_scene --benchmark_filter=BM_CoupledVsFluid --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <ctime>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cases/case_reader.hpp"
#include "run/alloc_counter.hpp"
#include "run/scene_paths.hpp"
#include "sph/parallel.hpp"

namespace {

namespace fs = std::filesystem;
using demsph::run::RunResult;
using nlohmann::json;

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
    state.counters["particle_steps/s"] =
        benchmark::Counter(items, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["peak_heap_bytes"] = double(heap.peak);
    state.counters["allocations"] = double(heap.allocations);
    fs::remove_all(dir);
  })->Unit(benchmark::kMillisecond);
}

/// CPU time of the process, all threads [s].
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

/// A paper case against its fluid alone (issue 17, "a scene pays only for what moves"), on `threads` threads:
/// counters fluid_particle_steps/s = fluid particles × steps / wall time, and the same over the process's CPU
/// time.
void registerCoupledVsFluid(const std::string& name, int threads,
                            std::function<RunResult(const demsph::run::RunOptions&)> run) {
  benchmark::RegisterBenchmark(
      ("BM_CoupledVsFluid/" + name + "/threads:" + std::to_string(threads)).c_str(),
      [run, threads](benchmark::State& state) {
        const demsph::sph::ScopedThreads use(threads);
        const fs::path dir = fs::temp_directory_path() / ("demsph_bench_scene_" + std::to_string(::getpid()));
        std::ostringstream log;
        const demsph::run::RunOptions options{dir, true, 1e9, &log};
        RunResult r;
        double steps = 0, cpu = 0;
        for (auto _ : state) {
          const double c0 = processCpuSeconds();
          r = run(options);
          cpu += processCpuSeconds() - c0;
          steps += double(r.summary.steps);
        }
        if (r.unstable) state.SkipWithError(("unstable: " + r.summary.diagnostic).c_str());
        state.counters["fluid_particles"] = double(r.summary.fluidParticles);
        state.counters["bodies"] = double(r.summary.bodies);
        state.counters["steps"] = double(r.summary.steps);
        state.counters["fluid_particle_steps/s"] =
            benchmark::Counter(double(r.summary.fluidParticles) * steps, benchmark::Counter::kIsRate);
        // Over the CPU time of all threads: on one thread, a rate that a busy
        // machine disturbs less than the wall time.
        state.counters["fluid_particle_steps/cpu_s"] = double(r.summary.fluidParticles) * steps / cpu;
        fs::remove_all(dir);
      })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

/// A shipped paper case cut to `end` (one output, no VTK).
json paperCase(const std::string& name, double end) {
  json doc =
      demsph::cases::loadJsonFile(demsph::verification::sourceFile("data/cases/paper/" + name + ".json"));
  doc["time"] = {{"end", end}};
  doc["output"] = {{"interval", end}, {"vtk", false}};
  return doc;
}

/// The fluid of a coupled scene alone: its particles (those the bodies left), no bodies, no monitors.
demsph::run::FluidScene fluidAlone(const demsph::run::CoupledScene& coupled) {
  demsph::run::FluidScene f = coupled.fluid;
  f.monitors.clear();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  namespace run = demsph::run;
  namespace bench = demsph::verification;
  const auto parse = [](const json& doc, const char* file) {
    return demsph::cases::parseCase(doc, file, ".");
  };
  const run::FluidScene fluid = run::buildFluidScene(parse(bench::fluidSceneDoc(), "shear_wave.json"));
  const run::CoupledScene fluidCoupled =
      bench::fluidAsCoupled(parse(bench::fluidSceneDoc(), "shear_wave.json"));
  const run::DemScene dem = run::buildDemScene(parse(bench::demSceneDoc(), "hertz_impact.json"));
  const run::CoupledScene demCoupled = bench::demAsCoupled(bench::demSceneDoc(), "hertz_impact.json");
  const run::CoupledScene coupled =
      run::buildCoupledScene(parse(bench::coupledSceneDoc(), "couette_s10_l1.json"));
  registerScene("fluid/own_path", [&](const run::RunOptions& o) { return bench::runOwnPath(fluid, o); });
  registerScene("fluid/coupled_path",
                [&](const run::RunOptions& o) { return bench::runCoupledPath(fluidCoupled, o); });
  registerScene("dem/own_path", [&](const run::RunOptions& o) { return bench::runOwnPath(dem, o); });
  registerScene("dem/coupled_path",
                [&](const run::RunOptions& o) { return bench::runCoupledPath(demCoupled, o); });
  registerScene("coupled/own_path",
                [&](const run::RunOptions& o) { return bench::runCoupledPath(coupled, o); });
  // The paper's coupled Couette (2000 particles, 400 tiles) and fixed icosahedron (7944 particles, 800 tiles
  // and the grain), ~150 steps each, against the same particles without the bodies.
  std::vector<std::pair<std::string, run::CoupledScene>> paper;
  paper.emplace_back("couette_s10_l1",
                     run::buildCoupledScene(parse(paperCase("couette_s10_l1", 5e-7), "couette_s10_l1.json")));
  paper.emplace_back("icosahedron_fixed", run::buildCoupledScene(parse(paperCase("icosahedron_fixed", 5e-7),
                                                                       "icosahedron_fixed.json")));
  std::vector<run::FluidScene> alone;
  for (const auto& p : paper) alone.push_back(fluidAlone(p.second));
  for (std::size_t i = 0; i < paper.size(); ++i)
    for (int threads : {1, 2}) {
      registerCoupledVsFluid(paper[i].first + "/coupled", threads, [&, i](const run::RunOptions& o) {
        return bench::runCoupledPath(paper[i].second, o);
      });
      registerCoupledVsFluid(paper[i].first + "/fluid_only", threads,
                             [&, i](const run::RunOptions& o) { return bench::runOwnPath(alone[i], o); });
    }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
