# Header-only physics variants (detectors now; kernels, laws and couplings in later issues).
add_library(demsph_kernels INTERFACE)
target_include_directories(demsph_kernels INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/demsph>)
# OpenMP for the loops of the header-only layers built on the kernels (reference/sph, reference/coupling).
target_link_libraries(demsph_kernels INTERFACE demsph_geometry Boost::headers OpenMP::OpenMP_CXX)
