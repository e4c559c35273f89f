# The thin CLI: parses arguments (CLI11) and calls the libraries. One file per system; a system's verbs are
# compiled only when its module is built (HNAV_HAVE_<MODULE>). The front-end `hnav` holds the tsp verbs and starts
# `hnav-<system>` for every other system (systems.hpp), so each executable links only its own module's libraries.

# The plumbing every executable shares: verb registry, numeric flag checks, progress, the parse-and-run entry point.
add_library(hnav_cli STATIC command.cpp run.cpp)
target_link_libraries(hnav_cli PUBLIC hnav::core CLI11::CLI11 nlohmann_json::nlohmann_json hnav_options)
if(HNAV_HAVE_VIZ)
  target_link_libraries(hnav_cli PUBLIC hnav::viz)  # the terminal progress bar
endif()
target_include_directories(hnav_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(hnav_cli PRIVATE HNAV_VERSION="${PROJECT_VERSION}")
hnav_have_definitions(hnav_cli PUBLIC)

# system → "module;register function;verb files"
set(cli_systems
  "map|viz|registerMapCommands|map_commands"
  "explore|explore|registerExploreCommands|explore_commands"
  "features|features|registerFeaturesCommands|features_commands"
  "slam|slam|registerSlamCommands|slam_commands"
  "gl|gl|registerGlCommands|gl_commands"
  "scene|scene|registerSceneCommands|scene_commands"
  "nbv|nbv|registerNbvCommands|nbv_commands"
  "directions|directions|registerDirectionsCommands|directions_commands,directions_bench_commands"
  "coverage|coverage|registerCoverageCommands|coverage_commands"
  "demo|demo|registerDemoCommand|demo_command")
set(HNAV_SYSTEM_EXECUTABLES "")
foreach(entry IN LISTS cli_systems)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 system)
  list(GET parts 1 module)
  list(GET parts 2 register)
  list(GET parts 3 files)
  string(REPLACE "," ";" files "${files}")
  string(TOUPPER ${module} upper)
  if(NOT HNAV_HAVE_${upper})
    continue()
  endif()
  configure_file(system_main.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/hnav_${system}_main.cpp @ONLY)
  list(TRANSFORM files APPEND .cpp)
  add_executable(hnav-${system} ${CMAKE_CURRENT_BINARY_DIR}/hnav_${system}_main.cpp ${files})
  target_link_libraries(hnav-${system} PRIVATE hnav_cli hnav::${module})
  set_target_properties(hnav-${system} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  list(APPEND HNAV_SYSTEM_EXECUTABLES hnav-${system})
endforeach()
if(HNAV_HAVE_ROSBAG)
  # slam run reads TUM rosbags too (src/slam/rosbag).
  target_link_libraries(hnav-slam PRIVATE hnav_slam_rosbag)
  target_compile_definitions(hnav-slam PRIVATE HNAV_HAVE_ROSBAG=1)
endif()
set(HNAV_SYSTEM_EXECUTABLES ${HNAV_SYSTEM_EXECUTABLES} PARENT_SCOPE)

set(front_sources main.cpp)
set(front_deps hnav_cli)
if(HNAV_HAVE_TSP)
  list(APPEND front_sources tsp_commands.cpp)
  list(APPEND front_deps hnav::tsp)
endif()
add_executable(hnav ${front_sources})
target_link_libraries(hnav PRIVATE ${front_deps})
set_target_properties(hnav PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(HNAV_SYSTEM_EXECUTABLES)
  add_dependencies(hnav ${HNAV_SYSTEM_EXECUTABLES})  # building `hnav` builds every system it can start
endif()
