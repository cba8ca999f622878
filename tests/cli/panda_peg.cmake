# The second arm's bundled problem end to end (docs/robots.md, "A second arm"): `ece plan` on
# data/problems/panda_peg.json with a fixed seed and iteration budget must solve it, and
# `ece execute` of that plan must succeed in at least MIN_RATE of TRIALS executions.
#   cmake -DEXE=... -DP=<data/problems> -DPLANNER=... -DSEED=... -DITERATIONS=... -DTRIALS=...
#         -DMIN_RATE=... -DWORKDIR=... -P panda_peg.cmake
file(MAKE_DIRECTORY ${WORKDIR})
set(plan ${WORKDIR}/plan.json)
execute_process(COMMAND ${EXE} plan ${P}/panda_peg.json --planner ${PLANNER} --seed ${SEED}
                        --time-limit 1e9 --max-iterations ${ITERATIONS} -o ${plan}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "EXACT_SOLUTION")
  message(FATAL_ERROR "ece plan panda_peg ${PLANNER} seed ${SEED}: exit ${rc}\n${out}${err}")
endif()
execute_process(COMMAND ${EXE} execute ${P}/panda_peg.json ${plan} --trials ${TRIALS} --seed 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "success rate +([0-9.]+)")
  message(FATAL_ERROR "ece execute panda_peg: exit ${rc}\n${out}${err}")
endif()
set(rate ${CMAKE_MATCH_1})
if(rate LESS ${MIN_RATE})
  message(FATAL_ERROR "panda_peg ${PLANNER} seed ${SEED}: success rate ${rate} < ${MIN_RATE}\n${out}")
endif()
if("${out}${err}" MATCHES "AddressSanitizer|runtime error")
  message(FATAL_ERROR "sanitizer report:\n${out}${err}")
endif()
file(REMOVE_RECURSE ${WORKDIR})
message(STATUS "panda_peg ${PLANNER} seed ${SEED}: solved, success rate ${rate} over ${TRIALS}")
