# YADE's Polyhedra as a second peer for the exact overlap and the linear_volume force (yade_pairs_test.sh;
# docs/benchmarks.md, "YADE"). Label `yade`: 15-30 s on a loaded 2-core machine; skipped (exit 77) when yade
# is not installed.
# It needs demsph_bench_yade_pairs (benchmarks/), so it exists only where the benchmarks are built.
if(DEMSPH_BUILD_BENCHMARKS)
  add_test(NAME yade_pairs_cross_check
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/yade_pairs_test.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
  set_tests_properties(yade_pairs_cross_check PROPERTIES LABELS yade SKIP_RETURN_CODE 77 TIMEOUT 300
                       ENVIRONMENT "${DEMSPH_TEST_ENVIRONMENT}")
endif()
