# Π through the tool: `ece sequence` writes a plan that `ece execute` runs (docs/sequencing.md).
# Fails unless the success rate over the trials is at least MIN_RATE.
#   cmake -DEXE=... -DPROBLEM=<problem.json> -DTRIALS=1000 -DMIN_RATE=0.9 -DWORKDIR=... -P sequence_execute.cmake
file(MAKE_DIRECTORY ${WORKDIR})
execute_process(COMMAND ${EXE} sequence ${PROBLEM} -o ${WORKDIR}/plan.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ece sequence exited with ${rc}: ${out}${err}")
endif()
execute_process(COMMAND ${EXE} execute ${PROBLEM} ${WORKDIR}/plan.json --trials ${TRIALS} --seed 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ece execute exited with ${rc}: ${out}${err}")
endif()
string(REGEX MATCH "success rate +([0-9.]+)" _ "${out}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "no success rate in: ${out}")
endif()
if(CMAKE_MATCH_1 LESS MIN_RATE)
  message(FATAL_ERROR "success rate ${CMAKE_MATCH_1} < ${MIN_RATE}: ${out}")
endif()
file(REMOVE_RECURSE ${WORKDIR})
message(STATUS "PASS: sequence_execute ${PROBLEM} success rate ${CMAKE_MATCH_1}")
