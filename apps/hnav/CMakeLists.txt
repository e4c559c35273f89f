# The thin CLI: parses arguments (CLI11) and calls the libraries. One file per system.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hnav ${cli_sources})
target_link_libraries(hnav PRIVATE hnav::core hnav::viz hnav::tsp hnav::explore hnav::features hnav::gl hnav::scene hnav::directions hnav::demo CLI11::CLI11 hnav_options)
target_compile_definitions(hnav PRIVATE HNAV_VERSION="${PROJECT_VERSION}")
set_target_properties(hnav PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# Every verb file includes CLI11 and nlohmann/json: parsed once (CI builds the CLI twice, Release and ASan).
target_precompile_headers(hnav PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <string> <vector> <functional>)
