# `demsph run`: the fluid sections of the case format, the dispatch over the registries, the output writers
# read back independently, the step loop (watchdog, time-step check, Mach warning, progress, determinism and
# two statements of physics), and the command line end to end.
demsph_add_test(run_case_format_test SOURCES fluid_case_reader_test.cpp)
target_link_libraries(run_case_format_test PRIVATE demsph_cases)
demsph_add_test(run_output_test SOURCES vtk_output_test.cpp)
target_link_libraries(run_output_test PRIVATE demsph_io demsph_cases)
demsph_add_test(run_dispatch_test SOURCES run_dispatch_test.cpp)
target_link_libraries(run_dispatch_test PRIVATE demsph_run)
demsph_add_test(run_loop_test SOURCES run_loop_test.cpp)
target_link_libraries(run_loop_test PRIVATE demsph_run)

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
  set_tests_properties(${name} PROPERTIES LABELS default TIMEOUT 300)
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
demsph_add_run_cli_test(cli_run_unstable_exit_3 ARGS run ${sph}/unstable_dt.json --out @OUT@ EXIT_CODE 3
  STDERR_REGEX "demsph: unstable: step [0-9]+ \\(t = [^)]+\\): particle [0-9]+: density [0-9.]+ kg/m\\^3 is outside"
  NO_NONFINITE FILES summary.json series.csv fluid.pvd fluid_000000.vtp
  SUMMARY "status=unstable" "steps>0")
demsph_add_run_cli_test(cli_run_refused_dt ARGS run ${sph}/refused_dt.json --out @OUT@ EXIT_CODE 1
  STDERR_REGEX "refused_dt\\.json: /time/dt: dt = 7\\.063e-09 s is 2 × the stability limit 3\\.531e-09 s at t = 0 \\(the smallest of: acoustic [^,]+, viscous [^,]+, force 0\\.25 sqrt\\(h/max\\|a\\|\\) = none \\(no acceleration\\)\\), above the allowed margin of 1\\.25 ×")
demsph_add_run_cli_test(cli_run_mach_warning ARGS run ${sph}/fast_flow.json --out @OUT@ EXIT_CODE 0
  STDERR_REGEX "warning: Mach number max\\|v\\|/c = 0\\.2126 > 0\\.1 at t = 0 s" SUMMARY "status=ok" "max_mach>0.2")
demsph_add_run_cli_test(cli_run_progress ARGS run ${sph}/fast_flow.json --out @OUT@ --progress-after 0
  EXIT_CODE 0 STDERR_REGEX "demsph: step 1, t = [^ ]+ s of 1e-08 s \\([0-9]+ %\\), [^ ]+ steps/s, ETA .*demsph: done: ")
demsph_add_run_cli_test(cli_run_quiet_silences_progress
  ARGS run ${sph}/fast_flow.json --out @OUT@ --progress-after 0 --quiet EXIT_CODE 0
  STDERR_NOT_REGEX "demsph: (step|done)" STDERR_REGEX "warning: Mach number")
demsph_add_run_cli_test(cli_run_bodies_refused ARGS run ${sph}/fluid_with_body.json --out @OUT@ EXIT_CODE 1
  STDERR_REGEX "fluid_with_body\\.json: /bodies: DEM bodies are not supported by `run` yet \\(issue: polyhedral DEM\\)")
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
