# Geometry verification: closed forms, topology, mass properties, overlap, closest point, degenerate inputs.
# Every test compares the library with an independent value (geometry_oracles.hpp: brute-force vertex
# enumeration, divergence-theorem moments, seeded Monte Carlo, brute-force closest point) or a closed form.
# geometry_topology_test and overlap_test also hold the sampled statements on 10× larger samples (and geodesic
# spheres refined further): the suites TopologySlow and OverlapSlow, label `slow`.
foreach(name geometry_oracles_test geometry_closed_forms_test geometry_topology_test mass_properties_test
             overlap_test closest_point_test degenerate_inputs_test shell_particles_test)
  demsph_add_test(${name} SOURCES ${name}.cpp)
endforeach()
