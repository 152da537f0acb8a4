# CTest install.consumer (cmake/EthoarenaInstall.cmake): a user's `cmake --install` followed by
# a project outside the tree that calls find_package(ethoarena). Fails on any step.
#   -DBUILD_DIR= -DSOURCE_DIR= -DWORK_DIR= -DGENERATOR= -DCXX=
file(REMOVE_RECURSE ${WORK_DIR})
set(stage ${WORK_DIR}/stage)

function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step(install ${CMAKE_COMMAND} --install ${BUILD_DIR} --component devel --prefix ${stage})
foreach(f lib/cmake/ethoarena/ethoarenaConfig.cmake include/ethoarena/five/linguistic.hpp
          share/ethoarena/scenes/sst/dog.model)
  if(NOT EXISTS ${stage}/${f})
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()
step(configure ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/consumer
     -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_PREFIX_PATH=${stage})
step(build ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
step(run ${WORK_DIR}/consumer/ethoarena_consumer ${SOURCE_DIR}/tests/data/cli/two_rules.fll 2.5
     ${SOURCE_DIR}/tests/data/friq/cartpole_58ep_rulebase.txt)
# two_rules.fll: y = x / 10; the reference 58-episode base balances cart-pole for 1000 steps.
if(NOT step_output MATCHES "y\\(2\\.5\\) = 0\\.25[0-9]*\n" OR
   NOT step_output MATCHES "cartpole: 1000 steps")
  message(FATAL_ERROR "unexpected output of the consumer:\n${step_output}")
endif()
message(STATUS "consumer output:\n${step_output}")
