# Running a case: the scene built from a CaseDef, the dispatch from the model's names to one instantiation of
# the SPH solver, the DEM or the coupled run (run_case.cpp); the one step loop (step_loop.hpp) with its
# monitors, watchdog and progress, driving the fluid run (run_model_impl.hpp, instantiated for every fluid
# registry combination in the two run_model_*.cpp, one per scalar type), the DEM run (run_dem_impl.hpp,
# instantiated for every DEM combination in run_dem.cpp) and the coupled run (run_coupled_impl.hpp, in the two
# run_coupled_*.cpp; its DEM side from run_coupled_dem.cpp); `demsph study` (study.cpp: one case over a grid
# of settings, cost and error per run).
add_library(demsph_run STATIC
  scene.cpp
  scene_limits.cpp
  monitors.cpp
  progress.cpp
  run_output.cpp
  step_loop.cpp
  run_case.cpp
  run_model.cpp
  run_model_double.cpp
  run_model_float.cpp
  run_dem.cpp
  run_coupled_double.cpp
  run_coupled_float.cpp
  run_coupled_dem.cpp
  study.cpp)
target_include_directories(demsph_run PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/reference>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/demsph>)
target_link_libraries(demsph_run PUBLIC demsph_cases demsph_dem demsph_io demsph_kernels $<BUILD_INTERFACE:demsph_warnings>)
