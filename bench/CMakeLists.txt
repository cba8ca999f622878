# Benchmarks: programs that run ece and a peer side by side and print ratios.
# Each area owns its folder; peers are optional and each bench says what it skipped.
set(ECE_BENCH_DIR ${CMAKE_CURRENT_SOURCE_DIR})  # for common/ (shared helpers of the benches)
function(ece_add_bench name)
  cmake_parse_arguments(B "" "" "LIBS" ${ARGN})
  add_executable(bench_${name} ${B_UNPARSED_ARGUMENTS})
  target_link_libraries(bench_${name} PRIVATE ece::app ece_warnings ${B_LIBS})
  target_compile_definitions(bench_${name} PRIVATE ECE_DATA_DIR="${ECE_DATA_DIR}")
  target_include_directories(bench_${name} PRIVATE ${ECE_BENCH_DIR})
endfunction()

foreach(area geometry robot scene planning ompl workspace sequencing granular)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
