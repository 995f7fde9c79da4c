<?xml version="1.0"?>
<package format="2">
  <name>considerate</name>
  <version>0.1.0</version>
  <description>Considerate: multi-task social navigation for Pepper. Launch files, rviz config,
    URDF, maps, rostests and the Rust node executables (bin/, linked by setup.sh).
    The repository's top-level launch/ urdf/ maps/ rviz/ test/ are links to the folders here.</description>
  <maintainer email="considerate@example.invalid">Considerate</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>considerate_msgs</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <test_depend>rostest</test_depend>
</package>
