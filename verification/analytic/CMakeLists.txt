# Analytic references (header-only: couette.hpp, stokes.hpp) for the paper's validation cases, each checked
# against an independent value: a Crank–Nicolson solution, Boost.Math quadrature, the equivalent series form,
# the geometry library, and the numbers of method.md §5.
demsph_add_test(analytic_test SOURCES analytic_test.cpp)
target_link_libraries(analytic_test PRIVATE Boost::headers)
# Head-on collision oracle (collision.hpp) against Hertz's closed form, the damped oscillator, quadrature.
demsph_add_test(collision_test SOURCES collision_test.cpp)
target_link_libraries(collision_test PRIVATE Boost::headers)
