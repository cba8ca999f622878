find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One Catch2 main, compiled once and shared by every test executable.
add_library(ece_catch_main STATIC catch_main.cpp)
target_link_libraries(ece_catch_main PUBLIC Catch2::Catch2 ece_warnings)
# Only the test runner's own code is here (option parsing, reporters): -O0 builds it in a third
# of the time and no test runs slower.
target_compile_options(ece_catch_main PRIVATE -O0)
if(ECE_SANITIZE)
  # GCC 12 at -O1 with ASan reports -Wmaybe-uninitialized inside libstdc++'s std::function as
  # Catch2's main instantiates it (std_function.h), a false positive outside our code.
  target_compile_options(ece_catch_main PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()

# ece_add_test(<name> <sources...> [LIBS <libs...>])
# Builds test_<name> and registers its Catch2 test cases with ctest.
function(ece_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(test_${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(test_${name} PRIVATE ece::app ece_catch_main ece_warnings ${T_LIBS})
  target_compile_definitions(test_${name} PRIVATE ECE_DATA_DIR="${ECE_DATA_DIR}")
  catch_discover_tests(test_${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 900)
endfunction()

# Each area owns its folder.
foreach(area geometry robot scene io viz belief sensing policy planning workspace sequencing app granular stats cli golden)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
