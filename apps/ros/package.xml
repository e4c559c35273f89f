<?xml version="1.0"?>
<!-- Lets roslaunch find hnav_explore as package "hnav" (ROS_PACKAGE_PATH=<prefix>/share/hnav); hnav itself is
     built with CMake, not catkin. -->
<package format="2">
  <name>hnav</name>
  <version>0.1.0</version>
  <description>hnav_explore: TSP-guided exploration (explore_lite drop-in)</description>
  <maintainer email="maintainers@users.noreply.hnav.example">hnav maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
</package>
