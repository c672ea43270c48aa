# DEM verification (reference/dem): statements of rigid-body physics against independent values — closed-form
# mass properties, conservation laws of the torque-free rotor, the Jacobi-elliptic solution of Euler's
# equations, the symmetric top's regular precession. Each executable runs in seconds in Release (small enough
# for a Debug + ASan build); rigid_body_test, dem_contact_test and pile_test also hold longer runs in suites
# named *Slow (label `slow`, verification/slow_mode.hpp).
function(demsph_dem_test name source)
  cmake_parse_arguments(ARG "" "LONG" "" ${ARGN})
  demsph_add_test(${name} SOURCES ${source} LONG "${ARG_LONG}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/reference)
endfunction()

demsph_dem_test(dem_rigid_body_test rigid_body_test.cpp)

# Contact variants and the contact loop (kernels/contact, kernels/detectors, reference/dem/dem_solver.hpp).
# dem_contact_test's slow suite runs only the Hertz refinement, finer and over more orientations (the other
# tests would repeat the default ones).
demsph_add_test(dem_contact_law_test SOURCES contact_law_test.cpp)
target_include_directories(dem_contact_law_test PRIVATE ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(dem_contact_law_test PRIVATE demsph_dem)
demsph_dem_test(dem_contact_test dem_contact_test.cpp)
target_link_libraries(dem_contact_test PRIVATE demsph_dem)
demsph_add_test(dem_broad_phase_test SOURCES broad_phase_test.cpp)
target_include_directories(dem_broad_phase_test PRIVATE ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(dem_broad_phase_test PRIVATE demsph_dem)
demsph_dem_test(dem_pile_test pile_test.cpp LONG "^DemPile[.]")
target_link_libraries(dem_pile_test PRIVATE demsph_dem)
demsph_add_test(dem_incline_test SOURCES incline_test.cpp)
target_include_directories(dem_incline_test PRIVATE ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(dem_incline_test PRIVATE demsph_dem)

# True spheres (shape "sphere"): the lens against two caps, the mass properties against bracketing polyhedra,
# and two-sphere collisions under hertz_liggghts and generalized_hertz against Hertz theory and the ODE oracle
# of verification/analytic/collision.hpp (Boost.Odeint).
demsph_add_test(dem_sphere_test SOURCES sphere_test.cpp)
target_include_directories(dem_sphere_test PRIVATE ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(dem_sphere_test PRIVATE demsph_dem Boost::headers)

# The automatic DEM step against the stiffest contact, a face landing on a face (a linear spring under both
# volume laws): the rebound within the velocity-Verlet bound at the promised steps per contact.
demsph_add_test(dem_face_contact_test SOURCES face_contact_step_test.cpp)
target_include_directories(dem_face_contact_test PRIVATE ${PROJECT_SOURCE_DIR}/reference)
target_link_libraries(dem_face_contact_test PRIVATE demsph_dem)
# A slurry grain pressed onto the workpiece carries its load through its contacts (issue 19).
demsph_dem_test(dem_pressed_grain_test pressed_grain_test.cpp)
target_link_libraries(dem_pressed_grain_test PRIVATE demsph_dem)
