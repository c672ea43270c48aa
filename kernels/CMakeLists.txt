# Header-only physics variants (detectors now; kernels, laws and couplings in later issues).
add_library(demsph_kernels INTERFACE)
target_include_directories(demsph_kernels INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/demsph>)
# OpenMP for the loops of the header-only layers built on the kernels (reference/sph, reference/coupling).
target_link_libraries(demsph_kernels INTERFACE demsph_geometry Boost::headers OpenMP::OpenMP_CXX)

# The proof that a variant is one header plus one registry line (docs/adding-a-variant.md): ON appends the
# test-only kernel of verification/variants/dummy_kernel.hpp to kernels::SmoothingKernels in every target, which
# then instantiates, tests and benchmarks it with no other edit. A build of its own: the whole tree recompiles.
option(DEMSPH_TEST_DUMMY_VARIANT "Add the test-only smoothing kernel verification/variants/dummy_kernel.hpp to the registry" OFF)
if(DEMSPH_TEST_DUMMY_VARIANT)
  target_compile_definitions(demsph_kernels INTERFACE DEMSPH_TEST_DUMMY_VARIANT)
  # (a test build: not meant to be installed, so the path is the build tree's only)
  target_include_directories(demsph_kernels INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/verification>)
endif()
