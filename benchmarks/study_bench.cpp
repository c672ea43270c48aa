// The accuracy-versus-cost grids of data/studies/*.json (`demsph study`, reference/run/study.cpp) as Google
// Benchmark runs: one benchmark per grid point, BM_Study/<study>/<axis>=<label>,..., one iteration (a run
// takes seconds), its time the run's wall time (manual time: the step loop and its output, not the case
// reading), with the counters
//   rel_error             |value − reference| / |reference| of the study's monitor
//   particle_steps/s      (fluid particles + bodies) × steps / wall time
//   cost                  wall seconds per simulated second
//   steps                 steps of the run
// so that one benchmark run gives time and accuracy side by side (issue 7). An unstable run is reported as
// an error ("unstable: <diagnostic>"). Arguments after the benchmark flags are study files; without any,
// every data/studies/*.json of the source tree. Each run writes into a temporary folder, removed afterwards.
//
//   build/bin/demsph_bench_study --benchmark_out=benchmarks/results/study.json --benchmark_out_format=json
//   build/bin/demsph_bench_study --benchmark_filter='shear_wave/.*scalar=double' data/studies/shear_wave.json
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cases/json_reader.hpp"
#include "run/study.hpp"

namespace {

namespace fs = std::filesystem;
using demsph::run::StudyDef;

void registerStudy(const fs::path& file) {
  auto study = std::make_shared<const StudyDef>(demsph::run::readStudy(file));
  const std::vector<nlohmann::json> docs = demsph::run::studyCases(*study);
  for (std::size_t i = 0; i < docs.size(); ++i) {
    std::string name = "BM_Study/" + study->name + "/";
    const std::vector<std::string> labels = demsph::run::studyRunLabels(*study, i);
    for (std::size_t a = 0; a < labels.size(); ++a)
      name += (a ? "," : "") + study->axes[a].name + "=" + labels[a];
    benchmark::RegisterBenchmark(
        name.c_str(),
        [study, doc = docs[i], i](benchmark::State& state) {
          const fs::path dir = fs::temp_directory_path() / ("demsph_bench_study_" + std::to_string(i));
          for (auto _ : state) {
            std::ostringstream log;
            const demsph::run::StudyRun r = demsph::run::runStudyPoint(*study, doc, i, dir, log);
            state.SetIterationTime(r.wallSeconds);
            if (!r.relError) {
              state.SkipWithError(("unstable: " + r.diagnostic).c_str());
              break;
            }
            state.counters["rel_error"] = *r.relError;
            state.counters["particle_steps/s"] = r.particleStepsPerSecond;
            state.counters["cost"] = r.simTime > 0.0 ? r.wallSeconds / r.simTime : 0.0;
            state.counters["steps"] = double(r.steps);
          }
          fs::remove_all(dir);
        })
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kSecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<fs::path> files(argv + 1, argv + argc);
  if (files.empty()) {
    for (const auto& entry : fs::directory_iterator(fs::path(DEMSPH_SOURCE_DIR) / "data" / "studies"))
      if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
  }
  try {
    for (const fs::path& f : files) registerStudy(f);
  } catch (const demsph::cases::CaseError& e) {
    std::cerr << "demsph_bench_study: " << e.what() << '\n';
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
