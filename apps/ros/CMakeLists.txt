# bin/hnav_explore (target hnav_explore_node; hnav_explore is the library): the ROS 1 exploration node,
# explore_lite's interface on hnav's strategies. ROS glue only; the decisions are hnav::explore's, which knows
# nothing of ROS.
# ROS 1's message headers need C++17 (std::allocator<void>::rebind is gone in C++20): the ROS translation units
# are C++17 and reach the library through explorer.hpp's plain types; explorer.cpp is C++20 like the library.
add_library(hnav_ros_explorer STATIC explorer.cpp)
target_link_libraries(hnav_ros_explorer PUBLIC hnav::explore PRIVATE hnav_options)
add_executable(hnav_explore_node main.cpp explore_node.cpp markers.cpp)
set_target_properties(hnav_explore_node PROPERTIES CXX_STANDARD 17)
target_link_libraries(hnav_explore_node PRIVATE hnav_ros_explorer PkgConfig::ROS nlohmann_json::nlohmann_json
                                                hnav_options)
set_target_properties(hnav_explore_node PROPERTIES OUTPUT_NAME hnav_explore
                                                   RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS hnav_explore_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES launch/explore.launch DESTINATION ${CMAKE_INSTALL_DATADIR}/hnav/launch)
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/hnav)
# roslaunch looks for the node inside the package's directory.
install(CODE "file(CREATE_LINK ../../${CMAKE_INSTALL_BINDIR}/hnav_explore
                   \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/hnav/hnav_explore SYMBOLIC)")
