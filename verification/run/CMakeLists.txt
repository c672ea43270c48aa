# `demsph run`: the fluid sections of the case format, the dispatch over the registries, the output writers
# read back independently, the step loop (watchdog, time-step check, Mach warning, progress, determinism and
# two statements of physics), and the command line end to end.
demsph_add_test(run_case_format_test SOURCES fluid_case_reader_test.cpp)
target_link_libraries(run_case_format_test PRIVATE demsph_cases)
demsph_add_test(run_output_test SOURCES vtk_output_test.cpp)
target_link_libraries(run_output_test PRIVATE demsph_io demsph_cases)
demsph_add_test(run_dispatch_test SOURCES run_dispatch_test.cpp)
target_link_libraries(run_dispatch_test PRIVATE demsph_run)
# Every coupled instantiation (kernel × EOS × wall coupling × scalar, from the registry lists) runs a short
# Couette flow between two plates: momentum balance to round-off, the plate force against η A V / s.
demsph_add_test(run_coupled_variants_test SOURCES coupled_variants_test.cpp)
target_link_libraries(run_coupled_variants_test PRIVATE demsph_run)
# A coupled run's scene.pvd: both files of every output time as parts 0 and 1, at fluid.pvd's times (< 1 s).
demsph_add_test(run_scene_output_test SOURCES scene_output_test.cpp)
target_link_libraries(run_scene_output_test PRIVATE demsph_run)
demsph_add_test(run_loop_test SOURCES run_loop_test.cpp)
target_link_libraries(run_loop_test PRIVATE demsph_run)
# Threads do not change a run: a fluid, a coupled and a DEM case on 1 and 2 threads, outputs hashed (~5 s).
demsph_add_test(run_thread_determinism_test SOURCES thread_determinism_test.cpp)
target_link_libraries(run_thread_determinism_test PRIVATE demsph_run)
# Boundary-particle walls (fluid.walls): keys, scene, solver; the Couette flow against LIGGGHTS under `paper`
# (BoundaryParticleWallsPaper, 25 s).
demsph_add_test(run_boundary_particles_test SOURCES boundary_particles_test.cpp
                PAPER "^BoundaryParticleWallsPaper[.]")
target_link_libraries(run_boundary_particles_test PRIVATE demsph_run)

# End-to-end runs of build/bin/demsph, checked by run_cli_check.cmake (exit code, stdout/stderr, the files
# written and the values in summary.json, read with string(JSON)).
function(demsph_add_run_cli_test name)
  cmake_parse_arguments(ARG "NO_NONFINITE" "EXIT_CODE;STDOUT_REGEX;STDERR_REGEX;STDERR_NOT_REGEX"
                        "ARGS;FILES;SUMMARY" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/out/${name})
  string(REPLACE "@OUT@" "${out}" args "${ARG_ARGS}")
  string(REPLACE ";" "|" args "${args}")
  string(REPLACE ";" "|" files "${ARG_FILES}")
  string(REPLACE ";" "|" summary "${ARG_SUMMARY}")
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DDEMSPH=$<TARGET_FILE:demsph> "-DARGS=${args}" -DEXIT_CODE=${ARG_EXIT_CODE}
                   "-DSTDOUT_REGEX=${ARG_STDOUT_REGEX}" "-DSTDERR_REGEX=${ARG_STDERR_REGEX}"
                   "-DSTDERR_NOT_REGEX=${ARG_STDERR_NOT_REGEX}" -DOUT_DIR=${out} "-DFILES=${files}"
                   "-DSUMMARY=${summary}" -DNO_NONFINITE=${ARG_NO_NONFINITE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_check.cmake)
  set_tests_properties(${name} PROPERTIES LABELS default TIMEOUT 300 ENVIRONMENT "${DEMSPH_TEST_ENVIRONMENT}")
endfunction()

set(sph ${PROJECT_SOURCE_DIR}/data/cases/sph)
# The shipped example: the decaying shear wave of PEG300. E(t)/E(0) = exp(−2 ν k² t) = 0.1436 at 0.4 µs
# (E(0) = ¼ M U² = 1.017e-12 J); accepted within ±3 % (measured +0.8 %: SPH at λ = 24 h).
demsph_add_run_cli_test(cli_run_shear_wave ARGS run ${sph}/shear_wave.json --out @OUT@ --quiet EXIT_CODE 0
  STDERR_NOT_REGEX "." NO_NONFINITE
  FILES summary.json series.csv fluid.pvd fluid_000000.vtp fluid_000020.vtp
  SUMMARY "case=shear_wave" "status=ok" "model/kernel=cubic_spline" "model/eos=tait" "model/viscosity=morris"
          "model/scalar=double" "particles/fluid=3600" "particles/bodies=0" "sim_time>3.9999999e-07" "sim_time<4.0000001e-07" "steps>100"
          "monitors/energy/final>1.4166e-13" "monitors/energy/final<1.5042e-13" "monitors/energy/unit=J"
          "max_mach<0.0106" "max_mach>0.0105" "monitors/momentum/unit=kg m/s")
# Conservation through the CLI (the case's description derives the numbers): total momentum M·0.3 m/s =
# 3.39e-13 kg m/s along x stays so to 1e-12 relative (measured 7.5e-15 after 30 steps), 0 along y and z to
# 1e-24 (1e-11 of p_x; measured 2e-34); the particle count is constant; the kinetic energy falls (viscosity).
demsph_add_run_cli_test(cli_run_periodic_momentum ARGS run ${sph}/periodic_momentum.json --out @OUT@ --quiet EXIT_CODE 0
  STDERR_NOT_REGEX "." NO_NONFINITE FILES summary.json series.csv
  SUMMARY "status=ok" "particles/fluid=1000" "steps>20"
          "monitors/momentum/final/0>3.3899999999966e-13" "monitors/momentum/final/0<3.3900000000034e-13"
          "monitors/momentum/final/1>-1e-24" "monitors/momentum/final/1<1e-24"
          "monitors/momentum/final/2>-1e-24" "monitors/momentum/final/2<1e-24"
          "monitors/energy/final<9.0e-14" "monitors/energy/final>1e-14")
demsph_add_run_cli_test(cli_run_unstable_exit_3 ARGS run ${sph}/unstable_dt.json --out @OUT@ EXIT_CODE 3
  STDERR_REGEX "demsph: unstable: step [0-9]+ \\(t = [^)]+\\): particle [0-9]+: density [0-9.]+ kg/m\\^3 is outside"
  NO_NONFINITE FILES summary.json series.csv fluid.pvd fluid_000000.vtp
  SUMMARY "status=unstable" "steps>0")
demsph_add_run_cli_test(cli_run_refused_dt ARGS run ${sph}/refused_dt.json --out @OUT@ EXIT_CODE 1
  STDERR_REGEX "refused_dt\\.json: /time/dt: dt = 7\\.063e-09 s is 2 × the stability limit 3\\.531e-09 s at t = 0 \\(the smallest of: acoustic [^,]+, viscous [^,]+, force 0\\.25 sqrt\\(h/max\\|a\\|\\) = none \\(no acceleration\\)\\), above the allowed margin of 1\\.1 ×")
demsph_add_run_cli_test(cli_run_mach_warning ARGS run ${sph}/fast_flow.json --out @OUT@ EXIT_CODE 0
  STDERR_REGEX "warning: Mach number max\\|v\\|/c = 0\\.2126 > 0\\.1 at t = 0 s" SUMMARY "status=ok" "max_mach>0.2")
demsph_add_run_cli_test(cli_run_progress ARGS run ${sph}/fast_flow.json --out @OUT@ --progress-after 0
  EXIT_CODE 0 STDERR_REGEX "demsph: step 1, t = [^ ]+ s of 1e-08 s \\([0-9]+ %\\), [^ ]+ steps/s, ETA .*demsph: done: ")
demsph_add_run_cli_test(cli_run_quiet_silences_progress
  ARGS run ${sph}/fast_flow.json --out @OUT@ --progress-after 0 --quiet EXIT_CODE 0
  STDERR_NOT_REGEX "demsph: (step|done)" STDERR_REGEX "warning: Mach number")
demsph_add_run_cli_test(cli_run_bodies_refused ARGS run ${sph}/fluid_with_body.json --out @OUT@ EXIT_CODE 1
  STDERR_REGEX "fluid_with_body\\.json: /bodies/0/material: missing")
demsph_add_run_cli_test(cli_run_inspect_fluid_case ARGS inspect ${sph}/fluid_with_body.json EXIT_CODE 0
  STDOUT_REGEX "\"name\": \"cube\"")
demsph_add_run_cli_test(cli_run_unknown_kernel ARGS run ${sph}/bad_unknown_kernel.json --out @OUT@ EXIT_CODE 1
  STDERR_REGEX "bad_unknown_kernel\\.json: /model/kernel: expected one of \"cubic_spline\", \"quintic_spline\", \"wendland_c2\", found \"gaussian\"")
demsph_add_run_cli_test(cli_run_needs_out ARGS run ${sph}/shear_wave.json EXIT_CODE 2
  STDERR_REGEX "run: --out DIR is required")
demsph_add_run_cli_test(cli_run_missing_case ARGS run ${sph}/no_such_case.json --out @OUT@ EXIT_CODE 2
  STDERR_REGEX "no_such_case\\.json: no such file")
demsph_add_run_cli_test(cli_run_bad_option ARGS run ${sph}/shear_wave.json --out @OUT@ --fast EXIT_CODE 2
  STDERR_REGEX "run: unknown option '--fast'")
demsph_add_run_cli_test(cli_run_help ARGS --help EXIT_CODE 0 STDOUT_REGEX "run CASE\\.json --out DIR \\[--quiet\\]")
# --threads: the count in summary.json (the results do not depend on it: verification/run/thread_determinism_test);
# without it, OMP_NUM_THREADS sets it (3 here: neither the tests' 1 nor this machine's core count); a count that
# is not a whole number >= 1 is a usage error.
demsph_add_run_cli_test(cli_run_threads ARGS run ${sph}/periodic_momentum.json --out @OUT@ --quiet --threads 2
  EXIT_CODE 0 STDERR_NOT_REGEX "." SUMMARY "status=ok" "threads=2")
demsph_add_run_cli_test(cli_run_threads_from_environment ARGS run ${sph}/periodic_momentum.json --out @OUT@ --quiet
  EXIT_CODE 0 STDERR_NOT_REGEX "." SUMMARY "status=ok" "threads=3")
set_tests_properties(cli_run_threads_from_environment PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=3;OMP_WAIT_POLICY=passive")
demsph_add_run_cli_test(cli_run_bad_threads ARGS run ${sph}/shear_wave.json --out @OUT@ --threads 0 EXIT_CODE 2
  STDERR_REGEX "run: --threads expects a whole number >= 1, found '0'")

# DEM runs (reference/run/run_dem_impl.hpp): the DEM keys of the case format, runCase on DEM cases, and the
# command line on the shipped DEM cases.
demsph_add_test(run_dem_case_format_test SOURCES dem_case_reader_test.cpp)
target_link_libraries(run_dem_case_format_test PRIVATE demsph_cases)
demsph_add_test(run_dem_test SOURCES dem_run_test.cpp)
target_link_libraries(run_dem_test PRIVATE demsph_run)
# The slurry's monitors (issue 19): load split, contact histogram, grain contacts, statistics, relative
# viscosity on hand-computed scenes and a Hertz contact of known force.
demsph_add_test(run_slurry_monitors_test SOURCES slurry_monitors_test.cpp)
target_link_libraries(run_slurry_monitors_test PRIVATE demsph_run)
demsph_add_test(run_dem_cli_test SOURCES dem_cli_test.cpp)
target_compile_definitions(run_dem_cli_test PRIVATE DEMSPH_EXE="$<TARGET_FILE:demsph>")
add_dependencies(run_dem_cli_test demsph)

set(dem ${PROJECT_SOURCE_DIR}/data/cases/dem)
# The shipped Hertz impact: without damping the ball rebounds at the impact speed, +1 m/s. Verlet's energy error
# at 50 steps per contact is ~1e-4 (verification/dem HertzContact tests); the 1280-face ball turns a little of
# the impulse sideways: ±1e-3 on v_z, 1e-3 on v_x and v_y (measured: 0.9999996 m/s and 1e-17).
demsph_add_run_cli_test(cli_run_dem_hertz_impact ARGS run ${dem}/hertz_impact.json --out @OUT@ --quiet EXIT_CODE 0
  STDERR_NOT_REGEX "." NO_NONFINITE
  FILES summary.json series.csv bodies.pvd bodies_000000.vtp bodies_000015.vtp
  SUMMARY "case=hertz_impact" "status=ok" "model/detector=halfspace_overlap" "model/normal_law=generalized_hertz"
          "model/friction=none" "particles/fluid=0" "particles/bodies=2" "sim_time>2.9999999e-04" "sim_time<3.0000001e-04"
          "monitors/ball_velocity/final/2>0.999" "monitors/ball_velocity/final/2<1.001"
          "monitors/ball_velocity/final/0>-0.001" "monitors/ball_velocity/final/0<0.001"
          "monitors/ball_velocity/final/1>-0.001" "monitors/ball_velocity/final/1<0.001"
          "monitors/ball_velocity/unit=m/s" "monitors/contacts/final<0.5" "contacts_max=1" "impact_speed=1.0"
          "monitors/ball_force/unit=N")
# The shipped grain bed: 18 icosahedra in a periodic cell come to rest on a tiled floor and carry their weight,
# 18 m g = 1.39948e-4 N, to it (the floor's mean z contact force over the last 0.09 s of 0.3 s). At rest the two
# differ by the bed's momentum change over the window only: a residual kinetic energy of 1e-13 J (the bed's at
# 0.2 s) is ~1.2e-4 m/s and 1.9e-8 N, 1.4e-4 of the weight, so ±1e-3 (measured +2.8e-5). At rest: the final
# kinetic energy below 1e-4 of 18 m g × 1 mm = 1.4e-7 J (measured 3.9e-15 J). No warning: no contact is deeper
# than 0.1 × a grain's radius.
demsph_add_run_cli_test(cli_run_dem_grain_bed ARGS run ${dem}/grain_bed.json --out @OUT@ --quiet EXIT_CODE 0
  STDERR_NOT_REGEX "." NO_NONFINITE FILES summary.json series.csv
  SUMMARY "case=grain_bed" "status=ok" "particles/bodies=67"
          "monitors/floor_force/mean/2>-1.40088e-04" "monitors/floor_force/mean/2<-1.39808e-04"
          "monitors/energy/final>0" "monitors/energy/final<1.4e-11")
# 0.3 s of DEM (18 grains on 49 floor tiles): 30 s in Release, far over the 300 s timeout under the sanitizers (label `long`: the sanitizer
# run covers the DEM CLI path with the short cases above).
set_tests_properties(cli_run_dem_grain_bed PROPERTIES LABELS "default;long")
demsph_add_run_cli_test(cli_run_dem_unstable_exit_3 ARGS run ${dem}/unstable_dt.json --out @OUT@ EXIT_CODE 3
  STDERR_REGEX "demsph: unstable: step 2 \\(t = [^)]+\\): body \"ball\": speed \\|v\\| \\+ \\|ω\\| r = [0-9.]+ m/s exceeds 100 × the impact speed 1 m/s"
  NO_NONFINITE FILES summary.json series.csv bodies.pvd bodies_000000.vtp bodies_000001.vtp SUMMARY "status=unstable" "steps=1")
# Each bad DEM case fails with its own message (exit 1): at read time (inspect fails too) or in `run`.
function(demsph_add_dem_bad_case name regex)
  demsph_add_run_cli_test(cli_run_dem_bad_${name} ARGS run ${dem}/bad/${name}.json --out @OUT@ EXIT_CODE 1
    STDERR_REGEX "demsph: error: [^\n]*bad/${name}\\.json: ${regex}")
endfunction()
demsph_add_dem_bad_case(nu_out_of_range "/bodies/0/material/nu: expected a Poisson's ratio in \\[0, 0\\.5\\), found 0\\.5")
demsph_add_dem_bad_case(missing_material "/bodies/1/material: missing \\(required by `run`")
demsph_add_dem_bad_case(unknown_monitor_body "/monitors/v/body: expected the name of a body, one of \"ball\", \"floor\", found \"bal\"")
demsph_add_dem_bad_case(fluid_monitor "/monitors/rho/type: expected a DEM monitor type \\(this case has bodies and no \"fluid\"\\)")
demsph_add_dem_bad_case(unknown_motion "/bodies/1/motion: expected \"free\", \"fixed\" or")
demsph_add_dem_bad_case(velocity_of_fixed_body "/bodies/1/velocity: a fixed body takes no initial \"velocity\"")
demsph_add_dem_bad_case(short_periodic_axis "/domain/box: along the periodic axis x the domain is 0\\.004 m long, shorter than the largest sum of two bounding diameters")
demsph_add_dem_bad_case(refused_dt "/time/dt: dt = 1\\.624e-05 s is 10 × the DEM contact limit 1\\.624e-06 s at t = 0")
demsph_add_dem_bad_case(at_rest_without_dt "/time/dt: missing \\(the automatic DEM step resolves an impact at the impact speed, and it is 0 here")
demsph_add_dem_bad_case(no_free_body "/time/dt: missing \\(the automatic DEM step resolves the impacts of the free bodies, and this case has none")
demsph_add_dem_bad_case(missing_time "/time: missing \\(required by `run`")
demsph_add_dem_bad_case(unknown_detector "/model/detector: expected one of \"halfspace_overlap\", \"bounding_sphere\", \"single_plane\", found \"gjk\"")
# What run refuses, inspect still reads (a case without materials or time): inspect_pressed_boxes.json is
# two_boxes.json (a slab Vo = d = 0.25 m) with materials on A and B (E 1e9 Pa, ν 0.25) and a third box C, without
# one, overlapping A alike: Fn(A, B) = E* k sqrt(Vo d) = 1e9/(2 · 0.9375) · 4/(3 sqrt π) · 0.25 = 1.00300370e8 N
# (the regular expression checks 9 digits), Fn(A, C) null with its reason.
demsph_add_run_cli_test(cli_run_dem_inspect_normal_force ARGS inspect ${dem}/inspect_pressed_boxes.json EXIT_CODE 0
  STDOUT_REGEX "\"bodies\": \\[\n +\"A\",\n +\"B\"\n +\\],[^}]*\"normal_force\": 100300370[0-9.]*,\n +\"approach_rate\": 0\\.0\n.*\"bodies\": \\[\n +\"A\",\n +\"C\"\n +\\],[^}]*\"normal_force\": null,\n +\"normal_force_reason\": \"body \\\\\"C\\\\\" has no \\\\\"material\\\\\"\"")
demsph_add_run_cli_test(cli_run_dem_run_refuses_without_material ARGS run ${dem}/inspect_pressed_boxes.json --out @OUT@
  EXIT_CODE 1 STDERR_REGEX "inspect_pressed_boxes\\.json: /bodies/2/material: missing")

# The coupled keys of the case format: a body's "tile", model "wall_coupling", the monitors of a case with a
# fluid and bodies, and their errors (data/cases/coupled/bad).
demsph_add_test(run_coupled_case_format_test SOURCES coupled_case_reader_test.cpp)
target_link_libraries(run_coupled_case_format_test PRIVATE demsph_cases demsph_run)

# The README's headline: the paper's Couette flow (s = 10 µm, l = 1 µm, the paper's virtual-particle walls)
# prints the plate force beside η A V / s = 9.0 µN; the paper's scheme is biased high by +0 … +12 % (the
# coupling issue's band; measured +3.7 %), so the printed ratio is 1.0… or 1.1 (label paper: 15 s in Release).
# ("." stands for the printed ";" and brackets, which a CMake list argument does not hold as typed.)
demsph_add_run_cli_test(cli_run_headline_couette ARGS run ${PROJECT_SOURCE_DIR}/data/cases/paper/couette_s10_l1.json --out @OUT@ --quiet
  EXIT_CODE 0 NO_NONFINITE
  STDOUT_REGEX "plate_force: .9\\.[0-9]+e-06, .* N .mean of the last 20 % of the run.. reference .9e-06, 0, 0. N .eta A V / s, paper Eq\\. 39, A = 200 um.2.. mean/reference = 1\\.(0|1)[0-9]*"
  FILES summary.json series.csv
  SUMMARY "case=couette_s10_l1" "status=ok" "model/wall_coupling=virtual_particle" "coupling/fluid_particles_inside_solids=0"
          "monitors/plate_force/reference/source=eta A V / s, paper Eq. 39, A = 200 um^2")
set_tests_properties(cli_run_headline_couette PROPERTIES LABELS paper)

# `demsph study` (run/study.cpp): the product of the axes, each row from its run's own summary.json, an
# unstable run as a row, and the errors of a study file (a few seconds: 6 shear-wave runs of ~10 steps).
demsph_add_test(run_study_test SOURCES study_test.cpp)
target_link_libraries(run_study_test PRIVATE demsph_run)
# The verb's usage errors: --out is required, a study file that is not there (exit 2 both).
demsph_add_cli_test(cli_study_needs_out ARGS study ${PROJECT_SOURCE_DIR}/data/studies/shear_wave.json EXIT_CODE 2
                    STDERR_REGEX "study: --out DIR is required")
demsph_add_cli_test(cli_study_missing_file ARGS study ${PROJECT_SOURCE_DIR}/data/studies/none.json --out x EXIT_CODE 2
                    STDERR_REGEX "none\\.json: no such file")

# "Model only what a scene requires": a fluid-only and a DEM-only scene through their own path and through the
# coupled path with the absent physics empty, the same results, less peak heap on the own path
# (alloc_counter.cpp replaces this executable's operator new; the timing is in benchmarks/scene_bench.cpp).
demsph_add_test(run_scene_memory_test SOURCES scene_memory_test.cpp alloc_counter.cpp)
target_link_libraries(run_scene_memory_test PRIVATE demsph_run)
# "Geometry without allocation" (issue 17): a warm overlap, closest point and DEM step (a floor scene and a
# periodic chain through the broad phase's grid) allocate nothing (alloc_counter.cpp again; < 1 s).
demsph_add_test(run_allocation_test SOURCES allocation_test.cpp alloc_counter.cpp)
target_include_directories(run_allocation_test PRIVATE ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(run_allocation_test PRIVATE demsph_dem)
# Hostile cases through `demsph run`: refused before the first step, no stale summary left.
demsph_add_test(run_hostile_test SOURCES hostile_run_test.cpp)
target_link_libraries(run_hostile_test PRIVATE demsph_run)
target_compile_definitions(run_hostile_test PRIVATE DEMSPH_EXE="$<TARGET_FILE:demsph>")
add_dependencies(run_hostile_test demsph)
