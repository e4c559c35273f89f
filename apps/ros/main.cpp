// hnav_explore: the ROS 1 exploration node (explore_lite's topics, action and parameters; hnav's strategies).

#include <iostream>

#include <ros/ros.h>

#include "explore_node.hpp"
#include "hnav/core/error.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "explore");
  try {
    ros::NodeHandle nh, private_nh("~");
    hnav::ros_node::ExploreNode node(nh, private_nh, hnav::ros_node::readSettings(private_nh));
    ros::spin();
  } catch (const hnav::InputError& e) {
    std::cerr << "hnav: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "hnav: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
