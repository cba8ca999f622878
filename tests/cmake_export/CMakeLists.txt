# Consumers of an installed ece: find_package(ece) from an install prefix, one program of each
# kind. Built by .ci/run against `cmake --install build --prefix <tmp>`.
#  - ece_consumer: header-only (ece::ece): collision kernels, and a CERRT planner for a
#    sensor/noise combination the compiled library does not hold, instantiated here.
#  - ece_consumer_app: the compiled application layer (ece::app): solve a bundled problem file.
cmake_minimum_required(VERSION 3.24)
project(ece_consumer LANGUAGES CXX)
find_package(ece 0.1 REQUIRED)
add_executable(ece_consumer main.cpp)
target_link_libraries(ece_consumer PRIVATE ece::ece)
add_executable(ece_consumer_app main_app.cpp)
target_link_libraries(ece_consumer_app PRIVATE ece::app)
