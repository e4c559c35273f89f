# Helpers shared by all test suites (temporary directories, data-file lookup with skip messages).
add_library(hnav_test_support INTERFACE)
target_include_directories(hnav_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(hnav_test_support INTERFACE HNAV_CLI_PATH="$<TARGET_FILE:hnav>")

hnav_test_suite(NAME core DEPS hnav::core)
target_link_libraries(test_core PRIVATE PNG::PNG ZLIB::ZLIB)  # the PNG bit-depth test writes its own files
hnav_test_suite(NAME cli DEPS hnav::core NO_LEAK_CHECK)
add_dependencies(test_cli hnav)
hnav_test_suite(NAME tsp DEPS hnav::tsp)
hnav_test_suite(NAME explore DEPS hnav::explore)
hnav_test_suite(NAME features DEPS hnav::features)
add_dependencies(test_features hnav)
hnav_test_suite(NAME gl DEPS hnav::gl NO_LEAK_CHECK)
hnav_test_suite(NAME scene DEPS hnav::scene NO_LEAK_CHECK)
# the render tests build primitive shapes with the module's own helper
target_include_directories(test_scene PRIVATE ${PROJECT_SOURCE_DIR}/src/scene)
hnav_test_suite(NAME directions DEPS hnav::directions hnav_osmium)  # libosmium writes the PBF a test reads
target_compile_definitions(test_directions PRIVATE HNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
