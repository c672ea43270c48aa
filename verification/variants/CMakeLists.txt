# The claim that a variant is one header plus one registry line (docs/adding-a-variant.md), checked in the
# default build: dummy_variant_test.cpp compiles the registry with the test-only kernel of dummy_kernel.hpp
# appended (as the CMake option DEMSPH_TEST_DUMMY_VARIANT does for the whole tree) and asserts at compile time
# that it reaches the instantiation lists, the typed suites' type lists and the benchmark rows, and at run time
# its name and its closed form. The whole tree built with the option instantiates, tests and benchmarks it.
demsph_add_test(variants_dummy_test SOURCES dummy_variant_test.cpp)
target_include_directories(variants_dummy_test PRIVATE ${PROJECT_SOURCE_DIR}/reference)
