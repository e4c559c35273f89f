# rosbag input of `hnav slam run` (src/slam/rosbag): looked up only with HNAV_WITH_ROS, the slam module built and
# the sanitizers off. Sets HNAV_HAVE_ROSBAG and HNAV_ROSBAG_INCLUDE_DIRS / HNAV_ROSBAG_LIBRARIES.
# Debian's rosbag_storage.pc requires a pluginlib.pc that Debian does not ship, and rosbag/bag.h reaches pluginlib's
# headers (and through them class_loader, rcpputils, rcutils, ament_index_cpp), each one directory deeper than
# /usr/include; so the headers and libraries are found one by one.
set(HNAV_HAVE_ROSBAG OFF)
if(NOT HNAV_WITH_ROS OR HNAV_SANITIZE OR NOT HNAV_HAVE_SLAM)
  return()
endif()
set(HNAV_ROSBAG_INCLUDE_DIRS "")
set(missing "")
# header → the directory under the include path that holds it ("." for none), and the Debian package
foreach(entry rosbag/bag.h|.|librosbag-storage-dev sensor_msgs/Image.h|.|libsensor-msgs-dev
              pluginlib/class_loader.hpp|pluginlib|pluginlib-dev
              class_loader/multi_library_class_loader.hpp|class_loader|libclass-loader-dev
              rcpputils/shared_library.hpp|rcpputils|librcpputils-dev rcutils/shared_library.h|rcutils|librcutils-dev
              ament_index_cpp/get_package_prefix.hpp|ament_index_cpp|libament-index-cpp-dev)
  string(REPLACE "|" ";" parts ${entry})
  list(GET parts 0 header)
  list(GET parts 1 suffix)
  list(GET parts 2 package)
  string(MAKE_C_IDENTIFIER ${header} variable)
  find_path(HNAV_ROSBAG_${variable} ${header} PATH_SUFFIXES ${suffix})
  if(HNAV_ROSBAG_${variable})
    list(APPEND HNAV_ROSBAG_INCLUDE_DIRS ${HNAV_ROSBAG_${variable}})
  else()
    list(APPEND missing ${package})
  endif()
endforeach()
foreach(entry STORAGE:rosbag_storage SERIALIZATION:roscpp_serialization ROSTIME:rostime CPP_COMMON:cpp_common
              CONSOLE_BRIDGE:console_bridge)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 variable)
  list(GET parts 1 name)
  find_library(HNAV_ROSBAG_${variable}_LIBRARY ${name})
  if(NOT HNAV_ROSBAG_${variable}_LIBRARY)
    list(APPEND missing lib${name})
  endif()
endforeach()
if(missing)
  list(REMOVE_DUPLICATES missing)
  list(JOIN missing ", " text)
  message(STATUS "hnav: skipping rosbag input of slam run (missing ${text})")
  return()
endif()
list(REMOVE_DUPLICATES HNAV_ROSBAG_INCLUDE_DIRS)
set(HNAV_ROSBAG_LIBRARIES ${HNAV_ROSBAG_STORAGE_LIBRARY} ${HNAV_ROSBAG_SERIALIZATION_LIBRARY}
                          ${HNAV_ROSBAG_ROSTIME_LIBRARY} ${HNAV_ROSBAG_CPP_COMMON_LIBRARY}
                          ${HNAV_ROSBAG_CONSOLE_BRIDGE_LIBRARY})
set(HNAV_HAVE_ROSBAG ON)
