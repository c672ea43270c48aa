# SPH physics verification (reference/sph): statements of physics against independent values — closed forms,
# lattice sums of the discrete operators, the integrator's amplification, the brute-force pair oracle. Each file
# gives a default executable (seconds in Release; small enough for a Debug + ASan build) and a *_slow one
# (label `slow`, DEMSPH_SPH_SLOW=1) with finer resolutions, longer runs and the full kernel × scalar products.
function(demsph_sph_physics_test name source)
  cmake_parse_arguments(ARG "" "LONG" "" ${ARGN})
  demsph_add_test(${name} SOURCES ${source} LONG "${ARG_LONG}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/reference)
  demsph_add_test(${name}_slow SOURCES ${source} LABELS slow)
  target_include_directories(${name}_slow PRIVATE ${PROJECT_SOURCE_DIR}/reference)
  target_compile_definitions(${name}_slow PRIVATE DEMSPH_SPH_SLOW=1)
endfunction()

demsph_sph_physics_test(sph_shear_wave_test shear_wave_test.cpp)
demsph_sph_physics_test(sph_conservation_test conservation_test.cpp)
# The runs at and around the stability limits: 60 s each under the sanitizers (label `long`).
demsph_sph_physics_test(sph_time_step_test time_step_test.cpp LONG "Limit.*RunBelowTheLimit")
demsph_sph_physics_test(sph_compressed_lattice_test compressed_lattice_test.cpp)
demsph_sph_physics_test(sph_fast_path_test fast_path_test.cpp)
# No slow twin: one short run is the whole check.
demsph_add_test(sph_float_density_test SOURCES float_density_test.cpp)
target_include_directories(sph_float_density_test PRIVATE ${PROJECT_SOURCE_DIR}/reference)
