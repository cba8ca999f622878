# A consumer of an installed ece: find_package(ece) from an install prefix, link ece::ece.
# Built by .ci/run against `cmake --install build --prefix <tmp>`.
cmake_minimum_required(VERSION 3.24)
project(ece_consumer LANGUAGES CXX)
find_package(ece 0.1 REQUIRED)
add_executable(ece_consumer main.cpp)
target_link_libraries(ece_consumer PRIVATE ece::ece)
