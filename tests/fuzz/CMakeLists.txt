# libFuzzer targets of the loaders (docs/fuzzing.md); built with -DECE_FUZZ=ON and clang only,
# run by scripts/fuzz.sh. The library code they reach is compiled here with the fuzzer's
# coverage instrumentation, ASan and the UBSan checks that fuzzed numbers can trip: src/core
# (geometry, scene, io, workspace) and the part of ece::app that `ece execute` uses, not the
# solvers. Not all of -fsanitize=undefined: its alignment, null, pointer-overflow and bounds
# checks in Eigen's inner loops made loading a bundled scene 57 times slower (436 ms against
# 7.7 ms), too slow for 10^5 executions; the sanitizer stage of .ci/run runs the suite with all.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ECE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(ECE_FUZZ_UBSAN
    float-cast-overflow,signed-integer-overflow,shift,bool,enum,integer-divide-by-zero,return,unreachable,vla-bound,builtin)
set(ECE_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,${ECE_FUZZ_UBSAN} -fno-sanitize-recover=all
                   -fno-omit-frame-pointer)
set(_src ${PROJECT_SOURCE_DIR}/src)
add_library(ece_fuzz_support STATIC
            ${_src}/core/geometry.cpp ${_src}/core/scene.cpp ${_src}/core/io.cpp
            ${_src}/core/io/urdf_robot.cpp ${_src}/core/io/urdf_bodies.cpp
            ${_src}/core/workspace.cpp ${_src}/app/execute_problem.cpp execute_instances.cpp)
target_compile_definitions(ece_fuzz_support PUBLIC ECE_COMPILED_LIBRARY
                                                   ECE_DATA_DIR="${ECE_DATA_DIR}")
target_compile_options(ece_fuzz_support PUBLIC ${ECE_FUZZ_FLAGS})
# A problem file may name a URDF robot: the loader parses it with urdfdom (not instrumented).
target_link_libraries(ece_fuzz_support PUBLIC ece ece_warnings Threads::Threads
                                              urdfdom::urdfdom_model)

set(ECE_FUZZ_TARGETS problem scene plan policy execute)
foreach(t IN LISTS ECE_FUZZ_TARGETS)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE ece_fuzz_support)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,${ECE_FUZZ_UBSAN})
  set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
list(TRANSFORM ECE_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE _all)
add_custom_target(ece_fuzz DEPENDS ${_all})
