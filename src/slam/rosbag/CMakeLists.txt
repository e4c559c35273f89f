# TUM RGB-D rosbags as frames of `hnav slam run`, outside the slam module so that it knows no ROS.
# hnav_slam_bag_reader is the only code that sees ROS types: C++17, since ROS 1's message headers do not build as
# C++20 (std::allocator<void>::rebind is gone). hnav_slam_rosbag (C++20) turns its plain types into RgbdFrames.
add_library(hnav_slam_bag_reader STATIC bag_reader.cpp)
set_target_properties(hnav_slam_bag_reader PROPERTIES CXX_STANDARD 17)
target_include_directories(hnav_slam_bag_reader SYSTEM PRIVATE ${HNAV_ROSBAG_INCLUDE_DIRS})
target_link_libraries(hnav_slam_bag_reader PRIVATE ${HNAV_ROSBAG_LIBRARIES} hnav_options)

add_library(hnav_slam_rosbag STATIC rosbag_source.cpp)
target_link_libraries(hnav_slam_rosbag PUBLIC hnav::slam PRIVATE hnav_slam_bag_reader opencv_imgproc hnav_options)
# Not part of the installed slam module (its library is not installed): the header stays in the build tree.
set_property(GLOBAL APPEND PROPERTY HNAV_EXCLUDED_HEADERS_slam rosbag_source.hpp)
