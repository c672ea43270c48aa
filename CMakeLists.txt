cmake_minimum_required(VERSION 3.25)
project(demsph VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Coupled DEM-SPH for convex polyhedra (Nassauer, Liedke & Kuna 2016)")

# All dependencies come from Debian packages through find_package: nothing is vendored or downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
# Threads: OpenMP as GCC ships it (libgomp, part of the compiler: no package of its own). The parallel loops give
# the same results bit for bit on any number of threads (docs/benchmarks.md, "Threads").
find_package(OpenMP REQUIRED COMPONENTS CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEMSPH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(DEMSPH_BUILD_TESTS "Build the verification suite (needs GTest)" ON)
option(DEMSPH_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)

# A static library's objects need not wait for the libraries it links (it does not link them itself): without
# this, make builds geometry, then cases, then run one after the other, and -j2 leaves a core idle between them.
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)

# Warnings apply to the project's own targets only (not to Eigen or GTest headers, which are SYSTEM).
add_library(demsph_warnings INTERFACE)
target_compile_options(demsph_warnings INTERFACE -Wall -Wextra -Wpedantic)
# The sanitizer build compiles with -Og -g1 whatever the build type: AddressSanitizer and UBSan instrument the
# memory accesses and operations that -Og's light optimisation leaves (it keeps some locals in registers, which
# no sanitizer checks at any -O level), the tests run 5-10 x faster than at -O0 (measured on
# sph_conservation_test, dem_contact_test and sph_neighbour_search_test) and compile a little faster; -g1 keeps
# the file:line of every frame in the reports. A Debug build without DEMSPH_SANITIZE stays -O0 -g.
if(DEMSPH_SANITIZE)
  target_compile_options(demsph_warnings INTERFACE -Og -g1 -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(demsph_warnings INTERFACE -fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
add_subdirectory(reference)
add_subdirectory(kernels)

# `cmake --install build [--prefix P]`: the CLI (bin/demsph), the static libraries, every header under
# include/demsph (the layout of reference/ and kernels/, so `#include "geometry/overlap.hpp"` and
# `#include "kernels/registry.hpp"` read as in the tree), the shipped cases and shapes under share/demsph/data, and
# a CMake package: `find_package(demsph)` gives demsph::geometry, demsph::dem, demsph::io, demsph::cases,
# demsph::run and demsph::kernels (header-only), with their Debian dependencies found again by the package
# (Eigen3, Boost, nlohmann_json, OpenMP). Compiler warnings and the sanitizer flags stay with this build.
set(DEMSPH_LIBRARIES demsph_geometry demsph_dem demsph_io demsph_cases demsph_run demsph_kernels)
foreach(lib IN LISTS DEMSPH_LIBRARIES)
  string(REPLACE "demsph_" "" short ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short})
  add_library(demsph::${short} ALIAS ${lib})
endforeach()
install(TARGETS demsph ${DEMSPH_LIBRARIES} EXPORT demsphTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY reference/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/demsph FILES_MATCHING PATTERN "*.hpp"
        PATTERN "app" EXCLUDE)
install(DIRECTORY kernels DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/demsph FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/demsph/data PATTERN "_*.json" EXCLUDE)
install(EXPORT demsphTargets NAMESPACE demsph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demsph)
include(CMakePackageConfigHelpers)
configure_package_config_file(reference/demsph-config.cmake.in ${PROJECT_BINARY_DIR}/demsph-config.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demsph)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/demsph-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/demsph-config.cmake ${PROJECT_BINARY_DIR}/demsph-config-version.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demsph)

# Every test runs on one OpenMP thread (its results do not depend on the count: the tests that check that set
# their own), and a thread that waits sleeps instead of spinning: `ctest -j2` on two cores is not slowed by
# threads spinning for a core another test holds.
set(DEMSPH_TEST_ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
if(DEMSPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(verification)
endif()
if(DEMSPH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
