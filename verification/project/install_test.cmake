# ctest install_consumer: `cmake --install` of this build into a fresh prefix, then a project outside the tree
# (verification/project/consumer) configured with find_package(demsph) against that prefix only, built and run
# (it checks three numbers against closed forms), and the installed CLI run on the installed data: `demsph
# inspect` of data/cases/two_boxes.json must report the hand-computed overlap of the two boxes, 0.25 m^3 (dyadic
# numbers, so exact). Arguments: -DBUILD_DIR -DSOURCE_DIR -DWORK_DIR -DCXX [-DLAUNCHER].
cmake_minimum_required(VERSION 3.25)
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/demsph lib/cmake/demsph/demsph-config.cmake lib/cmake/demsph/demsph-config-version.cmake
          lib/cmake/demsph/demsphTargets.cmake include/demsph/geometry/overlap.hpp include/demsph/kernels/registry.hpp
          include/demsph/sph/fluid_solver.hpp share/demsph/data/cases/two_boxes.json)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install has no ${f}")
  endif()
endforeach()
file(GLOB libs ${prefix}/lib/libdemsph_*.a)
list(LENGTH libs nlibs)
if(NOT nlibs EQUAL 5)
  message(FATAL_ERROR "expected the 5 static libraries (geometry, dem, io, cases, run), found: ${libs}")
endif()

set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("configuring the consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/verification/project/consumer -B ${WORK_DIR}/consumer
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix} ${launcher})
run("building the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run("running the consumer" ${WORK_DIR}/consumer/consumer)
message("${out}")

run("the installed demsph inspect" ${prefix}/bin/demsph inspect ${prefix}/share/demsph/data/cases/two_boxes.json)
string(JSON volume GET "${out}" contacts 0 overlap_volume)
if(NOT volume EQUAL 0.25)
  message(FATAL_ERROR "installed demsph inspect: overlap volume ${volume}, expected 0.25 m^3")
endif()
message("installed demsph inspect two_boxes: overlap volume ${volume} m^3 (exact 0.25)")
