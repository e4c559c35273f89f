<!-- hnav_explore in place of explore_lite: the same topics, action and parameters, plus strategy and graph_file.
     roslaunch hnav explore.launch graph_file:=/path/to/building.graph.yaml   (see README, "Use from ROS") -->
<launch>
  <arg name="strategy" default="tsp"/>
  <arg name="graph_file" default=""/>
  <arg name="costmap_topic" default="map"/>
  <arg name="costmap_updates_topic" default="map_updates"/>
  <arg name="robot_base_frame" default="base_link"/>
  <node pkg="hnav" type="hnav_explore" name="explore" output="screen">
    <param name="strategy" value="$(arg strategy)"/>
    <param name="graph_file" value="$(arg graph_file)"/>
    <param name="costmap_topic" value="$(arg costmap_topic)"/>
    <param name="costmap_updates_topic" value="$(arg costmap_updates_topic)"/>
    <param name="robot_base_frame" value="$(arg robot_base_frame)"/>
    <param name="visualize" value="true"/>
    <param name="planner_frequency" value="1.0"/>
    <param name="progress_timeout" value="30.0"/>
    <param name="potential_scale" value="1.0"/>
    <param name="orientation_scale" value="0.3"/>
    <param name="gain_scale" value="0.0"/>
    <param name="tour_scale" value="100.0"/>
    <param name="min_frontier_size" value="0.25"/>
    <param name="robot_radius" value="0.2"/>
    <param name="transform_tolerance" value="0.3"/>
  </node>
</launch>
