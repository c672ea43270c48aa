# Geometry verification: closed forms, topology, mass properties, overlap, closest point, degenerate inputs.
# Every test compares the library with an independent value (geometry_oracles.hpp: brute-force vertex
# enumeration, divergence-theorem moments, seeded Monte Carlo, brute-force closest point) or a closed form.
# Labels: `default` and `slow` (one label each: demsph_add_test currently passes a label list to
# gtest_discover_tests unescaped, so a second label would be lost).
foreach(name geometry_oracles_test geometry_closed_forms_test geometry_topology_test mass_properties_test
             overlap_test closest_point_test degenerate_inputs_test shell_particles_test)
  demsph_add_test(${name} SOURCES ${name}.cpp LABELS default)
endforeach()

# The same statements on 10× larger samples (and geodesic spheres refined further): label `slow`.
demsph_add_test(geometry_topology_slow_test SOURCES geometry_topology_test.cpp LABELS slow)
target_compile_definitions(geometry_topology_slow_test PRIVATE DEMSPH_GEOMETRY_SLOW=1)
demsph_add_test(overlap_slow_test SOURCES overlap_test.cpp LABELS slow)
target_compile_definitions(overlap_slow_test PRIVATE DEMSPH_GEOMETRY_SLOW=1)
