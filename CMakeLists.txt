cmake_minimum_required(VERSION 3.24)
project(ece VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Motion generation with environmental constraints (Pall & Brock)")

option(ECE_BUILD_TESTS "Build the unit tests" ON)
option(ECE_BUILD_EXAMPLES "Build the ece command-line tool and examples" ON)
option(ECE_BUILD_BENCH "Build the benchmark programs" ON)
option(ECE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(ECE_FUZZ "Build the libFuzzer targets of the loaders (clang only; tests/fuzz, docs/fuzzing.md)" OFF)
option(ECE_WITH_PEERS "Look for the optional peers (FCL, OMPL, Bullet) for benches and cross-checks" ON)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
# URDF robots: parsed in ece::core only (src/core/io), never in a public header. urdfdom ships
# no version file, hence no version here.
find_package(urdfdom REQUIRED)

# ---------------------------------------------------------------------------
# The header-only library (ece::ece). Every public header is in the FILE_SET (installed), and
# ece_header_check (cmake/EceHeaderCheck.cmake) compiles each one on its own.
add_library(ece INTERFACE)
add_library(ece::ece ALIAS ece)
target_compile_features(ece INTERFACE cxx_std_20)
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(ece INTERFACE Eigen3::Eigen nanoflann::nanoflann nlohmann_json::nlohmann_json)
file(GLOB_RECURSE ECE_PUBLIC_HEADERS CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/include/ece/*.hpp" "${CMAKE_CURRENT_SOURCE_DIR}/include/ece/*.hxx")
target_sources(ece INTERFACE FILE_SET HEADERS BASE_DIRS include FILES ${ECE_PUBLIC_HEADERS})

# Warnings and sanitizers for everything we compile here (not for consumers).
add_library(ece_warnings INTERFACE)
target_compile_options(ece_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(ECE_SANITIZE)
  target_compile_options(ece_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                -fno-sanitize-recover=undefined)
  target_link_options(ece_warnings INTERFACE -fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)

# ---------------------------------------------------------------------------
# Optional peers, only for benches and cross-check tests.
if(ECE_WITH_PEERS)
  find_package(fcl QUIET)
  find_package(ompl QUIET)
  find_package(Bullet QUIET)
endif()
set(ECE_HAVE_FCL ${fcl_FOUND})
set(ECE_HAVE_OMPL ${ompl_FOUND})
set(ECE_HAVE_BULLET ${BULLET_FOUND})
message(STATUS "ece peers: FCL=${ECE_HAVE_FCL} OMPL=${ECE_HAVE_OMPL} Bullet=${ECE_HAVE_BULLET}")
include(cmake/EcePeers.cmake)

set(ECE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# The compiled layers (ece::core, ece::app): src/.
add_subdirectory(src)
include(cmake/EceHeaderCheck.cmake)
ece_add_header_check("${ECE_PUBLIC_HEADERS}")

if(ECE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(ECE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ECE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ECE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---------------------------------------------------------------------------
# Install and export: find_package(ece) -> ece::ece (header-only), ece::core, ece::app and ece::viz
# (compiled)
install(TARGETS ece ece_core ece_app ece_viz EXPORT eceTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT eceTargets NAMESPACE ece:: DESTINATION ${CMAKE_INSTALL_DATADIR}/ece/cmake)
configure_package_config_file(cmake/eceConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/eceConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/ece/cmake)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/eceConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/eceConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/eceConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_DATADIR}/ece/cmake)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ece/data)
