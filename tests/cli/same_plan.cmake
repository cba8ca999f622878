# The URDF WAM plans what the built-in WAM plans: `ece plan` on wam_wall.json and on
# wam_wall_urdf.json (the same problem but the robot) with one seed and iteration budget must
# write the same bytes, but for the "robot" field that names the problem's robot type.
#   cmake -DEXE=... -DP=<data/problems> -DPLANNER=... -DSEED=... -DWORKDIR=... -P same_plan.cmake
file(MAKE_DIRECTORY ${WORKDIR})
foreach(which wam_wall wam_wall_urdf)
  execute_process(COMMAND ${EXE} plan ${P}/${which}.json --planner ${PLANNER} --seed ${SEED}
                          --time-limit 1e9 --max-iterations 300 -o ${WORKDIR}/${which}.json
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc MATCHES "^[03]$")
    message(FATAL_ERROR "ece plan ${which} exited with ${rc}: ${err}")
  endif()
  file(READ ${WORKDIR}/${which}.json ${which})
endforeach()
string(REPLACE "\"robot\": \"urdf\"" "\"robot\": \"wam\"" wam_wall_urdf "${wam_wall_urdf}")
if(NOT wam_wall STREQUAL wam_wall_urdf)
  message(FATAL_ERROR "${PLANNER} seed ${SEED}: the URDF WAM's plan differs (${WORKDIR})")
endif()
file(REMOVE_RECURSE ${WORKDIR})
message(STATUS "${PLANNER} seed ${SEED}: same bytes but \"robot\"")
