# SPH variants (kernels/smoothing, kernels/eos, kernels/viscosity, kernels/registry.hpp) and the neighbour search
# (reference/sph): property suites typed over the registry lists, each checked against an independent value
# (exact integrals, Gauss quadrature, finite differences, closed forms, the brute-force pair oracle). The default
# set runs in ~1.5 s in Release and ~40 s of CPU in a Debug+ASan build (almost all of it the O(N²) oracle).
function(demsph_sph_variant_test name)
  demsph_add_test(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/reference)
endfunction()

demsph_sph_variant_test(sph_kernel_properties_test SOURCES kernel_properties_test.cpp)
demsph_sph_variant_test(sph_kernel_lattice_test SOURCES kernel_lattice_test.cpp)
demsph_sph_variant_test(sph_eos_test SOURCES eos_test.cpp)
demsph_sph_variant_test(sph_viscosity_test SOURCES viscosity_test.cpp)
demsph_sph_variant_test(sph_registry_test SOURCES registry_test.cpp)
demsph_sph_variant_test(sph_neighbour_search_test SOURCES neighbour_search_test.cpp)
# neighbour_search_test also holds the oracle comparisons with 8× the particles (64× the brute-force work),
# larger lattices with every offset and side of the 3 l shell: CellListMatchesBruteForceSlow, label `slow`
# (~25 s in Release).
