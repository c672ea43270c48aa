# Header-only physics variants (detectors now; kernels, laws and couplings in later issues).
add_library(demsph_kernels INTERFACE)
target_include_directories(demsph_kernels INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(demsph_kernels INTERFACE demsph_geometry Boost::headers)
