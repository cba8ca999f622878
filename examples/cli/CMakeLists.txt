file(GLOB ECE_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(ece_cli main.cpp ${ECE_CLI_COMMANDS})
set_target_properties(ece_cli PROPERTIES OUTPUT_NAME ece RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(ece_cli PRIVATE ece::viz ece_warnings CLI11::CLI11 Threads::Threads)
target_compile_definitions(ece_cli PRIVATE ECE_DATA_DIR="${ECE_DATA_DIR}")
install(TARGETS ece_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Every command parses CLI11 (header-only), nlohmann-json and Eigen before its own code:
# precompiled once for the tool's units.
target_precompile_headers(ece_cli PRIVATE <algorithm> <cmath> <cstdio> <functional> <string>
                          <vector> <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp> <CLI/CLI.hpp>)
