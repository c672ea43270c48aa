# The LIGGGHTS export (`demsph export liggghts`, issue 6; docs/liggghts.md).
# liggghts_export_test: every number of the deck against the case (and the lattice against the scene's
# latticePositions, the independent count), every refusal's message. liggghts_run_test (label `liggghts`):
# exports small decks and runs them with `liggghts` for 2 steps when it is on PATH (skipped otherwise).
demsph_add_test(liggghts_export_test SOURCES export_test.cpp)
target_link_libraries(liggghts_export_test PRIVATE demsph_cases demsph_run)
demsph_add_test(liggghts_run_test SOURCES liggghts_run_test.cpp LABELS liggghts)
target_link_libraries(liggghts_run_test PRIVATE demsph_cases)

# The verb end to end (demsph_add_cli_test of verification/cli: exit code and a regular expression on
# stderr): a Morris case is refused (exit 1, the key and the reason), a missing folder argument is a usage
# error (exit 2).
demsph_add_cli_test(cli_export_liggghts_refuses_morris
                           ARGS export liggghts ${PROJECT_SOURCE_DIR}/data/cases/sph/shear_wave.json
                                ${CMAKE_CURRENT_BINARY_DIR}/cli_export_morris
                           EXIT_CODE 1
                           STDERR_REGEX "shear_wave\\.json: /model/viscosity: \"morris\" is not representable in LIGGGHTS")
demsph_add_cli_test(cli_export_liggghts_needs_a_folder
                           ARGS export liggghts ${PROJECT_SOURCE_DIR}/data/cases/sph/shear_wave.json
                           EXIT_CODE 2 STDERR_REGEX "export liggghts takes a case file and a folder")
# The live cross-check (docs/cross-check.md): the shipped Couette case of data/cases/liggghts run by LIGGGHTS
# and by demsph, compared (labels `liggghts` and `paper`: a minute; skipped without liggghts).
demsph_add_test(liggghts_cross_check_test SOURCES couette_cross_check_test.cpp LABELS liggghts paper)
target_link_libraries(liggghts_cross_check_test PRIVATE demsph_cases demsph_run)
# The Hertz sphere collisions (data/cases/liggghts/sphere_collision.json at e = 1, 0.9, 0.5 and 1, 5 m/s) by
# LIGGGHTS, demsph's hertz_liggghts and the paper's generalized_hertz, against Hertz theory and the ODE oracle
# of verification/analytic/collision.hpp (labels `liggghts` and `long`: 6 s in Release, minutes under the
# sanitizers, which leave it out; skipped without liggghts).
demsph_add_test(liggghts_sphere_cross_check_test SOURCES sphere_cross_check_test.cpp LABELS liggghts long)
target_link_libraries(liggghts_sphere_cross_check_test PRIVATE demsph_cases demsph_run Boost::headers)
