# Google Benchmark programs (Debian libbenchmark-dev). Build: cmake --build <dir> --target demsph_bench_geometry
# Run and keep the numbers: see docs/benchmarks.md.
add_executable(demsph_bench_geometry geometry_bench.cpp)
target_link_libraries(demsph_bench_geometry PRIVATE demsph_geometry demsph_warnings benchmark::benchmark)
set_target_properties(demsph_bench_geometry PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# A smoke run (0.1 s) that proves the program starts and the rarest pair scene can still be drawn; no timing is
# checked. Label "bench", not "default": `ctest -L default` skips it, a plain `ctest` pays its 0.1 s. add_test is
# a no-op unless the top level enabled testing.
add_test(NAME bench_geometry_smoke
         COMMAND demsph_bench_geometry --benchmark_min_time=0.01
                 --benchmark_filter=BM_Overlap/overlapping|BM_Overlap/separated_edge_edge|BM_ClosestPoint/outside_gap_10pct)
# A scene that could not be drawn reports "ERROR OCCURRED" but exits 0: make that (and a stale filter) fail.
set_tests_properties(bench_geometry_smoke PROPERTIES LABELS bench ENVIRONMENT "${DEMSPH_TEST_ENVIRONMENT}" TIMEOUT 120
                     FAIL_REGULAR_EXPRESSION "ERROR OCCURRED;Failed to match any benchmarks")

# The SPH fluid solver: FluidSolver::step over the smoothing-kernel registry, double and float, 10³ … 10⁵ particles
# (docs/sph-validation.md). The scene comes from verification/sph_physics/sph_scenes.hpp, shared with the tests.
add_executable(demsph_bench_sph sph_bench.cpp)
target_link_libraries(demsph_bench_sph PRIVATE demsph_kernels demsph_warnings benchmark::benchmark)
target_include_directories(demsph_bench_sph PRIVATE ${PROJECT_SOURCE_DIR}/reference ${PROJECT_SOURCE_DIR}/verification)
set_target_properties(demsph_bench_sph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# Smoke run (~0.2 s): the smallest scene of the fast path for two kernels and the reference path; no timing checked.
add_test(NAME bench_sph_smoke
         COMMAND demsph_bench_sph --benchmark_min_time=0.01
                 "--benchmark_filter=^BM_FluidStep(Reference)?<cubic_spline,.double>/10$|^BM_FluidStep<wendland_c2,.float>/10$")
set_tests_properties(bench_sph_smoke PROPERTIES LABELS bench ENVIRONMENT "${DEMSPH_TEST_ENVIRONMENT}" TIMEOUT 120
                     FAIL_REGULAR_EXPRESSION "ERROR OCCURRED;Failed to match any benchmarks")

# The DEM: narrow phase per detector (pairs/s) and a bed of 10³ grains (body-steps/s, contacts/s); scenes from
# verification/dem/dem_scenes.hpp (docs/benchmarks.md).
add_executable(demsph_bench_dem dem_bench.cpp)
target_link_libraries(demsph_bench_dem PRIVATE demsph_dem demsph_warnings benchmark::benchmark)
target_include_directories(demsph_bench_dem PRIVATE ${PROJECT_SOURCE_DIR}/verification)
set_target_properties(demsph_bench_dem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# Smoke run (< 1 s): every detector once on both pair scenes and the small bed; no timing checked.
add_test(NAME bench_dem_smoke
         COMMAND demsph_bench_dem --benchmark_min_time=0.01 "--benchmark_filter=BM_Detect|BM_DemBed<.*>/n:4$")
set_tests_properties(bench_dem_smoke PROPERTIES LABELS bench ENVIRONMENT "${DEMSPH_TEST_ENVIRONMENT}" TIMEOUT 120
                     FAIL_REGULAR_EXPRESSION "ERROR OCCURRED;Failed to match any benchmarks")

# The accuracy-versus-cost grids of data/studies/ (one benchmark per run, counters rel_error, particle_steps/s,
# cost; docs/accuracy-vs-cost.md). Smoke run: the cheapest shear-wave point (~1 s).
add_executable(demsph_bench_study study_bench.cpp)
target_link_libraries(demsph_bench_study PRIVATE demsph_run demsph_warnings benchmark::benchmark)
target_compile_definitions(demsph_bench_study PRIVATE DEMSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(demsph_bench_study PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_test(NAME bench_study_smoke
         COMMAND demsph_bench_study
                 "--benchmark_filter=^BM_Study/shear_wave/kernel=cubic_spline,h_ratio=1.2,spacing=1um,scalar=double/"
                 ${PROJECT_SOURCE_DIR}/data/studies/shear_wave.json)
set_tests_properties(bench_study_smoke PROPERTIES LABELS bench ENVIRONMENT "${DEMSPH_TEST_ENVIRONMENT}" TIMEOUT 300
                     FAIL_REGULAR_EXPRESSION "ERROR OCCURRED;Failed to match any benchmarks")

# "Model only what a scene requires": a fluid-only and a DEM-only scene through their own path and through the
# coupled path with the absent physics empty, and a coupled scene (counters particle_steps/s, peak_heap_bytes,
# allocations; alloc_counter.cpp replaces operator new of this executable). Smoke run: each scene once.
add_executable(demsph_bench_scene scene_bench.cpp ${PROJECT_SOURCE_DIR}/verification/run/alloc_counter.cpp)
target_link_libraries(demsph_bench_scene PRIVATE demsph_run demsph_warnings benchmark::benchmark)
target_include_directories(demsph_bench_scene PRIVATE ${PROJECT_SOURCE_DIR}/verification)
target_compile_definitions(demsph_bench_scene PRIVATE DEMSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(demsph_bench_scene PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_test(NAME bench_scene_smoke COMMAND demsph_bench_scene --benchmark_min_time=0.001)
set_tests_properties(bench_scene_smoke PROPERTIES LABELS bench ENVIRONMENT "${DEMSPH_TEST_ENVIRONMENT}" TIMEOUT 300
                     FAIL_REGULAR_EXPRESSION "ERROR OCCURRED;Failed to match any benchmarks")

# demsph's side of the YADE comparison (benchmarks/yade_vs_demsph.sh, docs/benchmarks.md "YADE"): the exact
# overlap + linear_volume on a fixed set of 200 overlapping 18-plane grain pairs (BM_YadePairs), and the
# exports YADE's scripts read (--export-pairs FILE, --export-case CASE FILE). Smoke run: the benchmark once.
add_executable(demsph_bench_yade_pairs yade_pairs_bench.cpp)
target_link_libraries(demsph_bench_yade_pairs PRIVATE demsph_cases demsph_warnings benchmark::benchmark)
set_target_properties(demsph_bench_yade_pairs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_test(NAME bench_yade_pairs_smoke COMMAND demsph_bench_yade_pairs --benchmark_min_time=0.01)
set_tests_properties(bench_yade_pairs_smoke PROPERTIES LABELS bench ENVIRONMENT "${DEMSPH_TEST_ENVIRONMENT}" TIMEOUT 120
                     FAIL_REGULAR_EXPRESSION "ERROR OCCURRED;Failed to match any benchmarks")
