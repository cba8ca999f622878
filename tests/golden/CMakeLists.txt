# Same bytes: every bundled problem × planner × seed is replanned with the fixed iteration
# budget of tests/golden/cases.sh and compared with the plan recorded before the planning-core
# redesign (plans/*.json; conformant planners also the SHA-256 of their whole tree JSON).
# Regenerate only for an intended change of behaviour: bash tests/golden/make_goldens.sh build/bin/ece
if(NOT TARGET ece_cli)
  return()
endif()
file(STRINGS cases.sh _cases REGEX "^GOLDEN_")
foreach(_line IN LISTS _cases)
  string(REGEX REPLACE "^(GOLDEN_[A-Z]+)=\\((.*)\\)$" "\\1;\\2" _kv "${_line}")
  list(GET _kv 0 _key)
  list(GET _kv 1 _values)
  string(REPLACE " " ";" ${_key} "${_values}")
endforeach()
foreach(problem IN LISTS GOLDEN_PROBLEMS)
  set(iterations)
  foreach(_entry IN LISTS GOLDEN_ITERATIONS)
    if(_entry MATCHES "^${problem}:([0-9]+)$")
      set(iterations ${CMAKE_MATCH_1})
    endif()
  endforeach()
  foreach(planner IN LISTS GOLDEN_PLANNERS)
    foreach(seed IN LISTS GOLDEN_SEEDS)
      set(name ${problem}_${planner}_s${seed})
      add_test(NAME golden:${name}
               COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ece_cli>
                       -DPROBLEM=${ECE_DATA_DIR}/problems/${problem}.json -DPLANNER=${planner}
                       -DSEED=${seed} -DITERATIONS=${iterations}
                       -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/plans/${name}
                       -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/${name}
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/compare.cmake)
      set_tests_properties(golden:${name} PROPERTIES TIMEOUT 600 LABELS golden)
    endforeach()
  endforeach()
endforeach()
