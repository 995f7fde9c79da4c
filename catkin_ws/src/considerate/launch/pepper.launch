<launch>
  <!-- The real Pepper. naoqi_driver (ros-naoqi, not packaged by Debian) must be installed on
     the machine that runs this file when start_driver is true.
       roslaunch considerate pepper.launch nao_ip:=10.0.0.5                     (our navigation)
       roslaunch considerate pepper.launch nao_ip:=10.0.0.5 nav_backend:=ros    (gmapping/amcl/move_base)
     nav_backend:=considerate starts this project's nodes (map_server + localizer + navigator,
     or slam + navigator with mapping:=true); nav_backend:=ros starts the upstream navigation
     packages (map_server + amcl + move_base, or slam_gmapping + move_base with mapping:=true),
     which ./setup.sh builds (catkin_ws/upstream/README.md). -->
  <arg name="nao_ip" default="$(optenv NAO_IP 127.0.0.1)"/>
  <arg name="nao_port" default="$(optenv NAO_PORT 9559)"/>  <!-- NAOqi 2.8+: 9503 -->
  <arg name="network_interface" default="eth0"/>
  <!-- address of this machine's ROS master as seen from the driver -->
  <arg name="roscore_ip" default="$(optenv ROS_IP 127.0.0.1)"/>
  <!-- NAOqi 2.9+ needs a user and a password: pass naoqi_driver's user and password
       options in driver_extra_args -->
  <arg name="driver_extra_args" default=""/>
  <arg name="start_driver" default="true"/>
  <arg name="nav_backend" default="considerate"/>
  <arg name="mapping" default="false"/>
  <arg name="rviz" default="false"/>
  <!-- the home, a path prefix naming its files (as in sim.launch; docs/new_home.md) -->
  <arg name="home" default="$(find considerate)/maps/household"/>
  <arg name="map" default="$(arg home).yaml"/>
  <arg name="graph" default="$(arg home)_graph.yaml"/>
  <arg name="rooms" default="$(arg home)_rooms.yaml"/>
  <!-- the robot's start pose in the map frame (amcl's names); start_x/y/yaw override it -->
  <arg name="start" default="$(arg home)_start.yaml"/>
  <arg name="start_x" default=""/>
  <arg name="start_y" default=""/>
  <arg name="start_yaw" default=""/>
  <!-- mapping:=true explore:=true maps a new home by frontier exploration, map_file:=PREFIX
       saves it at the end; mapping alone: drive with a joystick or keyboard teleop -->
  <arg name="explore" default="false"/>
  <arg name="map_file" default=""/>

  <!-- the home's people (Human database seed) and where the live database is kept -->
  <arg name="people" default="$(arg home)_people.yaml"/>
  <arg name="people_db" default=""/>

  <param name="robot_description" textfile="$(find considerate)/urdf/pepper.urdf"/>
  <!-- joint states come from naoqi_driver (/joint_states) -->
  <node clear_params="true" pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <!-- naoqi_driver publishes under its private namespace /naoqi_driver/...; remap to the
       names this project uses. It subscribes /cmd_vel (ALMotion.move) which we keep, and
       /move_base_simple/goal (ALMotion.moveTo, frames odom/base_footprint only), which
       clashes with move_base's subscription to the same topic: one rviz "2D Nav Goal" would
       make NAOqi and move_base drive at once. Its subscription is moved out of the way. -->
  <node clear_params="true" if="$(arg start_driver)" pkg="naoqi_driver" type="naoqi_driver_node" name="naoqi_driver" required="true"
        output="screen" args="--qi-url=tcp://$(arg nao_ip):$(arg nao_port) --roscore_ip=$(arg roscore_ip) --network_interface=$(arg network_interface) --namespace=naoqi_driver $(arg driver_extra_args)">
    <remap from="/move_base_simple/goal" to="/naoqi_driver/move_base_simple/goal"/>
    <!-- the driver broadcasts odom -> base_link; our URDF is rooted at base_footprint
         (REP 105), so its tf goes into its own namespace and odom_tf_relay below turns
         /odom into odom -> base_footprint -->
    <remap from="/tf" to="/naoqi_driver/tf"/>
    <remap from="/naoqi_driver/laser" to="/scan"/>
    <remap from="/naoqi_driver/odom" to="/odom"/>
    <remap from="/naoqi_driver/camera/front/image_raw" to="/camera/front/image_raw"/>
    <remap from="/naoqi_driver/camera/front/camera_info" to="/camera/front/camera_info"/>
    <remap from="/naoqi_driver/camera/bottom/image_raw" to="/camera/bottom/image_raw"/>
    <remap from="/naoqi_driver/camera/bottom/camera_info" to="/camera/bottom/camera_info"/>
    <remap from="/naoqi_driver/camera/depth/image_raw" to="/camera/depth/image_raw"/>
    <remap from="/naoqi_driver/camera/depth/camera_info" to="/camera/depth/camera_info"/>
    <remap from="/naoqi_driver/sonar/front" to="/sonar/front"/>
    <remap from="/naoqi_driver/sonar/back" to="/sonar/back"/>
    <remap from="/naoqi_driver/imu/base" to="/imu/base"/>
    <remap from="/naoqi_driver/imu/torso" to="/imu/torso"/>
  </node>

  <!-- naoqi_driver's /odom (child base_link) as tf odom -> base_footprint, for both backends
       (docs/ros.md, odom_tf_relay) -->
  <node clear_params="true" pkg="considerate" type="odom_tf_relay" name="odom_tf_relay" required="true"/>

  <node clear_params="true" unless="$(arg mapping)" pkg="considerate" type="graph_markers" name="graph_markers" args="$(arg graph)" required="true" output="screen"/>
  <node clear_params="true" if="$(arg explore)" pkg="considerate" type="explore" name="explore" required="true" output="screen">
    <param name="map_file" value="$(arg map_file)"/>
  </node>
  <!-- navigation of either backend on the robot's /scan and /odom, no simulator:
       map_server + amcl (or SLAM with mapping:=true) + move_base (launch/navigation.launch) -->
  <include file="$(find considerate)/launch/navigation.launch">
    <arg name="nav_backend" value="$(arg nav_backend)"/>
    <arg name="mapping" value="$(arg mapping)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="simulator" value="false"/>
    <arg name="start" value="$(arg start)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
    <!-- amcl's default initial uncertainty: the robot is somewhere near its start -->
    <arg name="initial_cov_xx" value="0.25"/>
    <arg name="initial_cov_yy" value="0.25"/>
    <arg name="initial_cov_aa" value="0.0685"/>
  </include>

  <!-- Verbal perception (issue 5): recognised speech from the household's phones, as
       considerate_msgs/SpokenText on /speech or std_msgs/String on /speech/NAME_phone, becomes
       instructions on /instructions and replies on /considerate/say (docs/ros.md). The Human
       database lives in people_db (default $ROS_HOME/considerate/people.yaml) and starts as a
       copy of people when it does not exist yet. -->
  <!-- clock_start "YYYY-MM-DD HH:MM": the local time at ROS time 0; empty (on the robot):
       ROS time is wall time, in the machine's time zone -->
  <arg name="clock_start" default=""/>
  <node clear_params="true" unless="$(arg mapping)" pkg="considerate" type="verbal_perception" name="verbal_perception" required="true" output="screen">
    <param name="people" value="$(arg people_db)"/>
    <param name="initial_people" value="$(arg people)"/>
    <param name="graph" value="$(arg graph)"/>
    <param name="clock_start" value="$(arg clock_start)"/>
    <rosparam param="device_topics">{alex_phone: 10.0.0.11, bob_phone: 10.0.0.12, carol_phone: 10.0.0.13, dana_phone: 10.0.0.14, eli_phone: 10.0.0.15}</rosparam>
  </node>

  <!-- Visual perception (issue 7): the head cameras -> people's location, identity and activity -->
  <arg name="vision" default="true"/>
  <arg name="people_model" default=""/>  <!-- empty: vision_perception's default (launch/vision.launch) -->
  <arg name="object_model" default=""/>
  <include if="$(eval vision and not mapping)" file="$(find considerate)/launch/vision.launch">
    <arg name="graph" value="$(arg graph)"/>
    <arg name="rooms" value="$(arg rooms)"/>
    <arg name="people_model" value="$(arg people_model)"/>
    <arg name="object_model" value="$(arg object_model)"/>
  </include>

  <!-- ===== task planning (docs/task_planner.md): the task buffer, the plan, move_base goals
       node by node; travel times learned from this robot's own driving (travel_seed: a file to
       start from, e.g. a simulated run's HOME_travel_times.yaml; empty: from the fixed speed) ===== -->
  <arg name="planner" default="best"/>
  <arg name="start_node" default="-1"/>
  <arg name="buffer_file" default=""/>
  <arg name="travel_file" default=""/>
  <arg name="travel_seed" default=""/>
  <arg name="learn_travel" default="true"/>
  <arg name="pass_radius" default="0.5"/>
  <node clear_params="true" unless="$(arg mapping)" pkg="considerate" type="task_planner" name="task_planner" output="screen" respawn="true" respawn_delay="1">
    <param name="graph" value="$(arg graph)"/>
    <param name="planner" value="$(arg planner)"/>
    <param name="start_node" value="$(arg start_node)"/>
    <param name="speed" value="0.3"/>
    <param if="$(eval buffer_file != '')" name="buffer_file" value="$(arg buffer_file)"/>
    <param if="$(eval travel_file != '')" name="travel_file" value="$(arg travel_file)"/>
    <param name="travel_seed" value="$(arg travel_seed)"/>
    <param name="learn_travel" value="$(arg learn_travel)"/>
    <param name="pass_radius" value="$(arg pass_radius)"/>
  </node>

  <node clear_params="true" if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find considerate)/rviz/considerate.rviz"/>
</launch>
