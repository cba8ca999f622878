find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One Catch2 main, compiled once and shared by every test executable.
add_library(ece_catch_main STATIC catch_main.cpp)
target_link_libraries(ece_catch_main PUBLIC Catch2::Catch2 ece_warnings)
# The same language mode as the tests: Catch2 decides from __cplusplus whether it supports
# std::string_view, and clang's default (C++14) would leave its StringMaker undefined.
target_compile_features(ece_catch_main PUBLIC cxx_std_20)
# Only the test runner's own code is here (option parsing, reporters): -O0 builds it in 9.5 s
# instead of 23 s, and no test runs slower.
target_compile_options(ece_catch_main PRIVATE -O0)
if(ECE_SANITIZE)
  # GCC 12 at -O1 with ASan reports -Wmaybe-uninitialized inside libstdc++'s std::function as
  # Catch2's main instantiates it (std_function.h), a false positive outside our code.
  target_compile_options(ece_catch_main PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()

# The external headers every test unit parses (Catch2, Eigen, nlohmann-json, the standard
# library), precompiled once and reused by every test executable: it saves about 1.2 s of the
# 8-9 s a typical test unit takes (GCC 12, -O3). Only external headers: the library's own are
# checked for self-containment by ece_header_check, and a test still names what it uses. If a
# target's flags differ from these, the compiler ignores the precompiled file and parses the
# headers, so the fallback is only slower.
add_library(ece_test_pch OBJECT pch.cpp)
target_link_libraries(ece_test_pch PRIVATE ece::app ece_catch_main ece_warnings)
target_compile_definitions(ece_test_pch PRIVATE ECE_DATA_DIR="${ECE_DATA_DIR}")
target_precompile_headers(ece_test_pch PRIVATE
  <algorithm> <cmath> <cstdint> <functional> <limits> <map> <memory> <numbers> <optional>
  <random> <span> <sstream> <stdexcept> <string> <utility> <variant> <vector>
  <Eigen/Core> <Eigen/Geometry> <Eigen/Cholesky> <nlohmann/json.hpp> <catch2/catch.hpp>)

# Per-case time limit. Under ASan + UBSan the contingent cases run 15-35x slower than in
# Release (ConCERRT's 1000-execution honesty check took 409-742 s across sanitizer builds and
# over 900 s on one slower afternoon of the same machine), so the sanitizer build allows an hour.
if(ECE_SANITIZE)
  set(ECE_TEST_TIMEOUT 3600)
else()
  set(ECE_TEST_TIMEOUT 900)
endif()

# ece_add_test(<name> <sources...> [LIBS <libs...>] [COST <n>])
# Builds test_<name> and registers its Catch2 test cases with ctest. COST (default 0) makes
# `ctest -j` start the long cases first on a machine with no timing history (a fresh clone), so
# they do not end up as the tail of the run. `-w NoTests` makes an entry fail when its name
# matches no case: a ';' in a TEST_CASE name once split the name into two ctest entries that
# each ran nothing and passed.
function(ece_add_test name)
  cmake_parse_arguments(T "" "COST" "LIBS" ${ARGN})
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  add_executable(test_${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(test_${name} PRIVATE ece::app ece_catch_main ece_warnings ${T_LIBS})
  target_compile_definitions(test_${name} PRIVATE ECE_DATA_DIR="${ECE_DATA_DIR}")
  target_precompile_headers(test_${name} REUSE_FROM ece_test_pch)
  catch_discover_tests(test_${name} TEST_PREFIX "${name}:" EXTRA_ARGS -w NoTests PROPERTIES TIMEOUT ${ECE_TEST_TIMEOUT} COST ${T_COST})
endfunction()

# Each area owns its folder.
foreach(area geometry robot scene io viz belief sensing policy planning workspace sequencing app granular stats cli golden)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
