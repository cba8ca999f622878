# One golden case: plan it again and compare the plan JSON (and a conformant tree's SHA-256).
file(MAKE_DIRECTORY ${WORKDIR})
execute_process(COMMAND ${EXE} plan ${PROBLEM} --planner ${PLANNER} --seed ${SEED}
                        --time-limit 1e9 --max-iterations ${ITERATIONS}
                        -o ${WORKDIR}/plan.json --tree ${WORKDIR}/tree.json
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc MATCHES "^[023]$")
  message(FATAL_ERROR "ece plan exited with ${rc}: ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORKDIR}/plan.json ${EXPECTED}.json
                RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "${WORKDIR}/plan.json differs from ${EXPECTED}.json")
endif()
if(EXISTS ${EXPECTED}.tree.sha256)
  file(SHA256 ${WORKDIR}/tree.json actual)
  file(READ ${EXPECTED}.tree.sha256 expected)
  string(STRIP "${expected}" expected)
  if(NOT actual STREQUAL expected)
    message(FATAL_ERROR "tree JSON SHA-256 ${actual}, expected ${expected}")
  endif()
endif()
file(REMOVE_RECURSE ${WORKDIR})
message(STATUS "${PLANNER} seed ${SEED}: same bytes")
