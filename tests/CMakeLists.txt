# Helpers shared by all test suites (temporary directories, data-file lookup with skip messages).
add_library(hnav_test_support INTERFACE)
target_include_directories(hnav_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(hnav_test_support INTERFACE HNAV_CLI_PATH="$<TARGET_FILE:hnav>")

# One suite per module that is built (HNAV_HAVE_<MODULE>).
hnav_test_suite(NAME core DEPS hnav::core)
target_link_libraries(test_core PRIVATE PNG::PNG ZLIB::ZLIB)  # the PNG bit-depth test writes its own files
if(HNAV_HAVE_VIZ)
  hnav_test_suite(NAME viz DEPS hnav::viz)
endif()
# The CLI suite runs the map, tsp and explore verbs, and the directions and scene verbs when those are built.
if(HNAV_HAVE_VIZ AND HNAV_HAVE_TSP AND HNAV_HAVE_EXPLORE)
  set(cli_excluded "")
  if(NOT HNAV_HAVE_DIRECTIONS)
    list(APPEND cli_excluded directions_cli_test.cpp)
  endif()
  if(NOT HNAV_HAVE_SCENE)
    list(APPEND cli_excluded scene_cli_test.cpp)
  endif()
  if(NOT HNAV_HAVE_COVERAGE)
    list(APPEND cli_excluded coverage_cli_test.cpp)
  endif()
  if(NOT HNAV_HAVE_NBV)
    list(APPEND cli_excluded nbv_cli_test.cpp)
  endif()
  if(NOT HNAV_HAVE_DEMO)
    list(APPEND cli_excluded demo_cli_test.cpp)
  endif()
  hnav_test_suite(NAME cli DEPS hnav::core NO_LEAK_CHECK EXCLUDE ${cli_excluded})
  add_dependencies(test_cli hnav)
  hnav_have_definitions(test_cli PRIVATE)  # the demo test expects a section per module that is built
endif()
if(HNAV_HAVE_TSP)
  hnav_test_suite(NAME tsp DEPS hnav::tsp)
  target_include_directories(test_tsp PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the cut separators (tsp/cuts.hpp)
endif()
if(HNAV_HAVE_EXPLORE)
  hnav_test_suite(NAME explore DEPS hnav::explore)
endif()
if(HNAV_HAVE_FEATURES)
  hnav_test_suite(NAME features DEPS hnav::features)
  add_dependencies(test_features hnav)
endif()
if(HNAV_HAVE_SLAM)
  hnav_test_suite(NAME slam DEPS hnav::slam)
  add_dependencies(test_slam hnav)
endif()
if(HNAV_HAVE_ROSBAG)
  # slam run on rosbags: the tests write their bags with rosbag's C++ API (C++17, like src/slam/rosbag).
  add_library(hnav_test_bag_writer STATIC slam_rosbag/bag_writer.cpp)
  set_target_properties(hnav_test_bag_writer PROPERTIES CXX_STANDARD 17)
  target_include_directories(hnav_test_bag_writer SYSTEM PRIVATE ${HNAV_ROSBAG_INCLUDE_DIRS})
  target_link_libraries(hnav_test_bag_writer PRIVATE ${HNAV_ROSBAG_LIBRARIES} hnav_options)
  hnav_test_suite(NAME slam_rosbag DEPS hnav_slam_rosbag hnav_test_bag_writer EXCLUDE bag_writer.cpp)
  target_include_directories(test_slam_rosbag PRIVATE ${PROJECT_SOURCE_DIR}/tests/slam)  # the synthetic room
  add_dependencies(test_slam_rosbag hnav)
endif()
if(HNAV_HAVE_GL)
  hnav_test_suite(NAME gl DEPS hnav::gl NO_LEAK_CHECK)
endif()
if(HNAV_HAVE_SCENE)
  hnav_test_suite(NAME scene DEPS hnav::scene NO_LEAK_CHECK)
  # the render tests build primitive shapes with the module's own helper
  target_include_directories(test_scene PRIVATE ${PROJECT_SOURCE_DIR}/src/scene)
endif()
if(HNAV_HAVE_NBV)
  hnav_test_suite(NAME nbv DEPS hnav::nbv NO_LEAK_CHECK)
  target_include_directories(test_nbv PRIVATE ${PROJECT_SOURCE_DIR}/src/scene)  # box meshes for test scenes
  target_include_directories(test_nbv PRIVATE ${PROJECT_SOURCE_DIR}/tests/scene)  # the shared GL context
endif()
if(HNAV_HAVE_DIRECTIONS)
  hnav_test_suite(NAME directions DEPS hnav::directions hnav_osmium)  # libosmium writes the PBF a test reads
  target_compile_definitions(test_directions PRIVATE HNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(HNAV_HAVE_COVERAGE)
  hnav_test_suite(NAME coverage DEPS hnav::coverage)
  # the test scenes are built from the scene module's primitive shapes
  target_include_directories(test_coverage PRIVATE ${PROJECT_SOURCE_DIR}/src/scene)
endif()
# The Python module's pytest suite, one ctest entry per file (tests/python/test_*.py), on the module that
# `cmake --build` wrote to ${HNAV_PYTHON_DIR}; HNAV_CLI lets the tests compare with the CLI's output.
if(HNAV_HAVE_PYTHON AND NOT HNAV_PYTEST_FOUND)
  message(STATUS "hnav: skipping the Python tests (missing python3-pytest)")
elseif(HNAV_HAVE_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS python_tests)
    get_filename_component(stem ${file} NAME_WE)
    add_test(NAME python.${stem}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${stem} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${HNAV_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;HNAV_CLI=$<TARGET_FILE:hnav>;HNAV_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      TIMEOUT 300)
  endforeach()
endif()
# `pip install .` in seconds: pip packs the module this tree built (setup.py's HNAV_BUILD_DIR) and a fresh
# interpreter imports it from where pip installed it; only where pip, setuptools and wheel are installed.
if(HNAV_HAVE_PYTHON)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import setuptools, wheel, importlib.util; assert importlib.util.find_spec('pip')"
                  RESULT_VARIABLE pip_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(pip_rc EQUAL 0)
    add_test(NAME python.pip_wheel
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_wheel_check.py ${PROJECT_SOURCE_DIR}
                     ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/pip_wheel)
    set_tests_properties(python.pip_wheel PROPERTIES TIMEOUT 120)
  else()
    message(STATUS "hnav: skipping the pip install check (missing python3-pip, python3-setuptools or python3-wheel)")
  endif()
endif()
if(HNAV_HAVE_ROS)
  # The ROS node against a fake world (hnav's simulated robot behind /map, /tf and a move_base action server):
  # rosmaster on a free loopback port, lockstep on the world's /clock, everything killed at the end.
  # C++17 for ROS 1's message headers; the simulation (world_sim.cpp, C++20) sits behind plain types.
  add_library(hnav_ros_world_sim STATIC ros/world_sim.cpp)
  target_link_libraries(hnav_ros_world_sim PUBLIC hnav::explore PRIVATE hnav_options)
  add_executable(hnav_fake_world ros/fake_world.cpp)
  set_target_properties(hnav_fake_world PROPERTIES CXX_STANDARD 17)
  target_link_libraries(hnav_fake_world PRIVATE hnav_ros_world_sim PkgConfig::ROS nlohmann_json::nlohmann_json
                                                hnav_options)
  foreach(strategy tsp greedy)
    add_test(NAME ros_explore_integration_${strategy}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros/explore_integration.sh $<TARGET_FILE:hnav_explore_node>
                     $<TARGET_FILE:hnav_fake_world> $<TARGET_FILE:hnav> ${CMAKE_CURRENT_BINARY_DIR}/tmp/ros_${strategy})
    set_tests_properties(ros_explore_integration_${strategy} PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77
                         ENVIRONMENT HNAV_ROS_TEST_STRATEGY=${strategy})
  endforeach()
endif()
