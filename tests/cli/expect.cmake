# Runs one `ece` command line and checks its exit code and what it printed (stdout + stderr).
#   cmake -DEXE=... -DARGS="a;b;c" -DEXIT=2 -DREGEX="..." -DWORKDIR=... -P expect.cmake
# ARGS separates words with '|' (a CMake list cannot pass through add_test unescaped).
string(REPLACE "|" ";" argv "${ARGS}")
execute_process(COMMAND ${EXE} ${argv} WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE code
                OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
set(all "${out}${err}")
if(NOT "${code}" MATCHES "^${EXIT}$")
  message(FATAL_ERROR "ece ${argv}: exit code ${code}, expected ${EXIT}\n${all}")
endif()
if(NOT all MATCHES "${REGEX}")
  message(FATAL_ERROR "ece ${argv}: output does not match '${REGEX}':\n${all}")
endif()
if(all MATCHES "AddressSanitizer|runtime error|terminate called|Segmentation")
  message(FATAL_ERROR "ece ${argv}: crashed or sanitizer report:\n${all}")
endif()
message(STATUS "exit ${code}: ${all}")
