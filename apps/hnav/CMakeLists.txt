# The thin CLI: parses arguments (CLI11) and calls the libraries. One file per system; a system's verbs are
# compiled and registered only when its module is built (HNAV_HAVE_<MODULE>, see main.cpp).
set(cli_sources main.cpp command.cpp)
set(cli_deps hnav::core)
# verb file → the modules it needs
set(cli_verbs "map_commands:viz" "tsp_commands:tsp" "explore_commands:explore" "features_commands:features" "slam_commands:slam"
              "gl_commands:gl" "scene_commands:scene" "directions_commands:directions" "demo_command:demo")
foreach(entry IN LISTS cli_verbs)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 file)
  list(GET parts 1 module)
  string(TOUPPER ${module} upper)
  if(HNAV_HAVE_${upper})
    list(APPEND cli_sources ${file}.cpp)
    list(APPEND cli_deps hnav::${module})
  endif()
endforeach()
if(HNAV_HAVE_VIZ)
  list(APPEND cli_deps hnav::viz)  # the terminal progress bar and the tour picture of `tsp solve`
endif()
list(REMOVE_DUPLICATES cli_deps)
add_executable(hnav ${cli_sources})
target_link_libraries(hnav PRIVATE ${cli_deps} CLI11::CLI11 hnav_options)
target_compile_definitions(hnav PRIVATE HNAV_VERSION="${PROJECT_VERSION}")
hnav_have_definitions(hnav PRIVATE)
set_target_properties(hnav PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# Every verb file includes CLI11 and nlohmann/json: parsed once (CI builds the CLI twice, Release and ASan).
target_precompile_headers(hnav PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <string> <vector> <functional>)
