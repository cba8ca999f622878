ece_add_test(workspace_wavefront test_sphere_wavefront.cpp)
ece_add_test(workspace_problems test_wavefront_problems.cpp)

# Writes docs/wavefront_<problem>.svg: ece_wavefront_svg [problem-dir] [out-dir]. It links the
# compiled ece::core: with the header-only ece::ece it compiled io, scene, collision and the
# wavefront again from their headers (35 s, the heaviest unit but two); the header-only build
# is what tests/cmake_export and ece_header_check exercise.
add_executable(ece_wavefront_svg wavefront_svg.cpp)
target_link_libraries(ece_wavefront_svg PRIVATE ece::core ece_warnings)
target_compile_definitions(ece_wavefront_svg PRIVATE ECE_DATA_DIR="${ECE_DATA_DIR}")
