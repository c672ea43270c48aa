# SPH physics verification (reference/sph): statements of physics against independent values — closed forms,
# lattice sums of the discrete operators, the integrator's amplification, the brute-force pair oracle. Each
# executable's default tests take seconds in Release (small enough for a Debug + ASan build); its suites named
# *Slow (label `slow`, verification/slow_mode.hpp) run finer resolutions, longer runs and the full kernel ×
# scalar products.
function(demsph_sph_physics_test name source)
  cmake_parse_arguments(ARG "" "LONG" "" ${ARGN})
  demsph_add_test(${name} SOURCES ${source} LONG "${ARG_LONG}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/reference)
endfunction()

demsph_sph_physics_test(sph_shear_wave_test shear_wave_test.cpp)
demsph_sph_physics_test(sph_conservation_test conservation_test.cpp)
# The runs at and around the stability limits: 60 s each under the sanitizers (label `long`).
demsph_sph_physics_test(sph_time_step_test time_step_test.cpp LONG "Limit.*RunBelowTheLimit")
demsph_sph_physics_test(sph_fast_path_test fast_path_test.cpp)
# No slow suite in these two: the compressed lattice has no longer variant, one short run is the float check.
demsph_sph_physics_test(sph_compressed_lattice_test compressed_lattice_test.cpp)
demsph_sph_physics_test(sph_float_density_test float_density_test.cpp)
