# ROS1 bags (docs/rosbag.md) through Debian's rosbag_storage and ROS message headers. The packages'
# own CMake configurations pull in ament and catkin machinery that a plain CMake build cannot use
# (Debian 12 packages ROS 2's pluginlib beside ROS 1's rosbag_storage), so headers and libraries are
# found directly. The imported target fovx::ros_bag carries them; only the rosbag module links it.
find_path(FOVX_ROSBAG_INCLUDE_DIR rosbag/bag.h REQUIRED)
find_path(FOVX_SENSOR_MSGS_INCLUDE_DIR sensor_msgs/LaserScan.h REQUIRED)
find_path(FOVX_GEOMETRY_MSGS_INCLUDE_DIR geometry_msgs/TwistStamped.h REQUIRED)
find_path(FOVX_PLUGINLIB_INCLUDE_DIR pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib REQUIRED)
find_path(FOVX_CLASS_LOADER_INCLUDE_DIR class_loader/class_loader.hpp PATH_SUFFIXES class_loader REQUIRED)
find_path(FOVX_RCPPUTILS_INCLUDE_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils REQUIRED)
find_path(FOVX_RCUTILS_INCLUDE_DIR rcutils/types.h PATH_SUFFIXES rcutils REQUIRED)
find_path(FOVX_AMENT_INDEX_INCLUDE_DIR ament_index_cpp/get_package_prefix.hpp PATH_SUFFIXES ament_index_cpp REQUIRED)
set(_fovx_ros_libraries)
foreach(_lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
  find_library(FOVX_ROS_${_lib}_LIBRARY ${_lib} REQUIRED)
  list(APPEND _fovx_ros_libraries ${FOVX_ROS_${_lib}_LIBRARY})
endforeach()
add_library(fovx::ros_bag INTERFACE IMPORTED)
target_include_directories(fovx::ros_bag SYSTEM INTERFACE
  ${FOVX_ROSBAG_INCLUDE_DIR} ${FOVX_SENSOR_MSGS_INCLUDE_DIR} ${FOVX_GEOMETRY_MSGS_INCLUDE_DIR}
  ${FOVX_PLUGINLIB_INCLUDE_DIR} ${FOVX_CLASS_LOADER_INCLUDE_DIR} ${FOVX_RCPPUTILS_INCLUDE_DIR} ${FOVX_RCUTILS_INCLUDE_DIR}
  ${FOVX_AMENT_INDEX_INCLUDE_DIR})
target_link_libraries(fovx::ros_bag INTERFACE ${_fovx_ros_libraries})
