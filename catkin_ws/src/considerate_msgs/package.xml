<?xml version="1.0"?>
<package format="2">
  <name>considerate_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services of the Considerate multi-task social navigation stack:
    instructions (Table 4-1), humans (Table 3-1), the task buffer services and planner status.</description>
  <maintainer email="considerate@example.invalid">Considerate</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
