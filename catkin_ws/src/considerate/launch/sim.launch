<launch>
  <!-- Everything on one machine: the thesis household, Pepper's model and tf tree, and rviz.
       Later issues add the perception, planner and navigation nodes here.
         roslaunch considerate sim.launch              (with rviz)
         roslaunch considerate sim.launch rviz:=false  (headless)
         roslaunch considerate sim.launch vision:=true (simulated cameras + visual perception) -->
  <arg name="rviz" default="true"/>
  <!-- The home: a path prefix naming its files (docs/new_home.md). HOME.yaml + .pgm: the map;
       HOME_start.yaml: the robot's start pose in it (amcl's initial_pose_x/y/a); HOME_graph.yaml:
       the places; HOME_rooms.yaml: room outlines; HOME_people.yaml: the Human database's seed.
       Default: the thesis household (maps/household*). -->
  <arg name="home" default="$(find considerate)/maps/household"/>
  <arg name="map" default="$(arg home).yaml"/>
  <arg name="graph" default="$(arg home)_graph.yaml"/>
  <arg name="rooms" default="$(arg home)_rooms.yaml"/>
  <!-- the home's people (Human database seed) and where the live database is kept -->
  <arg name="people" default="$(arg home)_people.yaml"/>
  <arg name="people_db" default=""/>
  <arg name="rviz_config" default="$(find considerate)/rviz/considerate.rviz"/>
  <!-- the robot's start pose in the map frame (the household's: in the alley, off the graph
       nodes so rviz shows it unobstructed); start_x, start_y, start_yaw override it -->
  <arg name="start" default="$(arg home)_start.yaml"/>
  <arg name="start_x" default=""/>
  <arg name="start_y" default=""/>
  <arg name="start_yaw" default=""/>
  <!-- the simulated world, when it is not the home's map (a home mapped by SLAM in the
       simulator: world:=maps/flat.yaml world_start:=maps/flat_start.yaml) -->
  <arg name="world" default="$(arg map)"/>
  <arg name="world_start" default="$(arg start)"/>
  <!-- simulated clock: pepper_sim publishes /clock, speed_up times faster than real time -->
  <arg name="use_sim_time" default="false"/>
  <arg name="speed_up" default="1.0"/>
  <!-- on a simulated clock the simulation runs in lockstep (docs/ros.md, "Lockstep"): a loaded
       machine slows the day down instead of changing how the robot drives; speed_up is a cap.
       Only our navigation nodes take part: with nav_backend:=ros the clock runs free. -->
  <arg name="lockstep" default="$(arg use_sim_time)"/>
  <!-- the simulator's noise seed (launch/navigation.launch); empty: its default -->
  <arg name="sim_seed" default=""/>
  <!-- considerate: this project's navigation nodes; ros: upstream map_server, amcl and
       move_base (built by ./setup.sh); mapping:=true maps the home with SLAM instead (our slam
       node, or upstream slam_gmapping with ros; launch/navigation.launch) -->
  <arg name="nav_backend" default="considerate"/>
  <arg name="mapping" default="false"/>

  <param name="robot_description" textfile="$(find considerate)/urdf/pepper.urdf"/>

  <!-- mapping:=true maps a home that has no graph yet: no graph, planner or perception then;
       explore:=true drives to the nearest frontier until none is left and returns to the start,
       map_file:=PREFIX saves the map there at the end (PREFIX.yaml + .pgm) -->
  <arg name="explore" default="false"/>
  <arg name="map_file" default=""/>
  <!-- in lockstep the explorer is a member of the loop: it decides at its turns, on the map
       and goal results of that step, so an exploration does not depend on the machine's load -->
  <node clear_params="true" if="$(arg explore)" pkg="considerate" type="explore" name="explore" required="true" output="screen">
    <param name="map_file" value="$(arg map_file)"/>
  </node>
  <node clear_params="true" unless="$(arg mapping)" pkg="considerate" type="graph_markers" name="graph_markers" args="$(arg graph)" required="true" output="screen"/>
  <node clear_params="true" pkg="considerate" type="joint_states" name="joint_state_publisher" required="true" output="screen"/>
  <node clear_params="true" pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher" required="true"/>


  <!-- Navigation: simulator, map server, localizer (amcl's interface) and navigator
       (move_base's interface) of either backend; see launch/navigation.launch and docs/ros.md. -->
  <param if="$(arg use_sim_time)" name="/use_sim_time" value="true"/>
  <include file="$(find considerate)/launch/navigation.launch">
    <arg name="nav_backend" value="$(arg nav_backend)"/>
    <arg name="mapping" value="$(arg mapping)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="start" value="$(arg start)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="world_start" value="$(arg world_start)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
    <arg name="speed_up" value="$(arg speed_up)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="lockstep_extra_members" value="$(eval 'explore' if explore else '')"/>
    <arg name="sim_seed" value="$(arg sim_seed)"/>
  </include>

  <!-- ===== task planning: the design card's centre ===== -->
  <arg name="planner" default="best"/>
  <!-- the graph node the robot starts at; -1: the node nearest to the first /amcl_pose -->
  <arg name="start_node" default="-1"/>
  <!-- where the task buffer survives restarts; empty: $ROS_HOME/considerate/task_buffer.json -->
  <arg name="buffer_file" default=""/>
  <!-- travel times: learned into travel_file (default: beside the task buffer, named after it),
       starting from the home's travel_seed when nothing is learned yet; learn_travel:=false
       plans at the fixed speed; pass_radius: hand over to the next waypoint this close (m) -->
  <arg name="travel_file" default=""/>
  <arg name="travel_seed" default="$(arg home)_travel_times.yaml"/>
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
  <!-- scenario:=FILE plays a scripted day of requests and ends the launch when it is done -->
  <arg name="scenario" default=""/>
  <arg name="summary_file" default=""/>
  <!-- scenario_required:=false: the launch goes on after the day (./demo.sh ends it itself) -->
  <arg name="scenario_required" default="true"/>
  <node clear_params="true" if="$(eval scenario != '' and not mapping)" pkg="considerate" type="scenario_player" name="scenario_player"
        args="$(arg scenario)" output="screen" required="$(arg scenario_required)">
    <param name="planner" value="$(arg planner)"/>
    <param name="summary_file" value="$(arg summary_file)"/>
  </node>
  <!-- record:=FILE.bag records the run for `roslaunch considerate replay.launch bag:=FILE.bag` -->
  <arg name="record" default=""/>
  <node clear_params="true" if="$(eval record != '')" pkg="rosbag" type="record" name="rosbag_record" output="screen"
        args="-O $(arg record) /tf /tf_static /map /scan /odom /amcl_pose /particlecloud /instructions
              /considerate/status /considerate/markers /considerate/say /considerate/tablet
              /considerate/completed /considerate/rejected /considerate/global_plan /considerate/local_plan
              /move_base/goal /move_base/result /move_base/status /speech /considerate/verbal/result
              /considerate/vision/people /considerate/vision/detections /considerate/vision/status"/>

  <!-- Verbal perception (issue 5): recognised speech from the household's phones, as
       considerate_msgs/SpokenText on /speech or std_msgs/String on /speech/NAME_phone, becomes
       instructions on /instructions and replies on /considerate/say (docs/ros.md). The Human
       database lives in people_db (default $ROS_HOME/considerate/people.yaml) and starts as a
       copy of people when it does not exist yet. -->
  <!-- clock_start "YYYY-MM-DD HH:MM": the local time at ROS time 0 (what "at eight" and "what
       time is it" mean); empty: wall time (a simulated clock counts on from the wall time at start).
       Place names: the graph's nodes, plus the home's own names in <home>_places.yaml if any. -->
  <arg name="clock_start" default=""/>
  <node clear_params="true" unless="$(arg mapping)" pkg="considerate" type="verbal_perception" name="verbal_perception" required="true" output="screen">
    <param name="people" value="$(arg people_db)"/>
    <param name="initial_people" value="$(arg people)"/>
    <param name="graph" value="$(arg graph)"/>
    <param name="clock_start" value="$(arg clock_start)"/>
    <rosparam param="device_topics">{alex_phone: 10.0.0.11, bob_phone: 10.0.0.12, carol_phone: 10.0.0.13, dana_phone: 10.0.0.14, eli_phone: 10.0.0.15}</rosparam>
  </node>

  <!-- Visual perception in the simulator: vision:=true renders Pepper's head cameras in the
       household (sim_cameras: top, bottom and depth camera from the true pose, the people of
       people_sim in their shirt colours, camera_rate Hz of wall clock) and runs
       vision_perception on them (launch/vision.launch): people are seen, localized, recognised
       by shirt colour and written to the Human database. Needs the models (./setup.sh). -->
  <arg name="vision" default="false"/>
  <arg name="people_sim" default="$(find considerate)/maps/household_people_sim.yaml"/>
  <arg name="camera_rate" default="2.0"/>
  <arg name="people_model" default=""/>  <!-- empty: vision_perception's default (launch/vision.launch) -->
  <arg name="object_model" default=""/>
  <group if="$(eval vision and not mapping)">
    <node clear_params="true" pkg="considerate" type="sim_cameras" name="sim_cameras" required="true" output="screen">
      <param name="people" value="$(arg people_sim)"/>
      <param name="camera_rate" value="$(arg camera_rate)"/>
    </node>
    <!-- a frame is about 0.2 s of wall clock old when it is processed: speed_up times that in
         simulated time, so the stale-frame limit grows with the speed-up -->
    <include file="$(find considerate)/launch/vision.launch">
      <arg name="graph" value="$(arg graph)"/>
      <arg name="rooms" value="$(arg rooms)"/>
      <arg name="max_age" value="$(eval max(1.0, 0.4 * float(speed_up)))"/>
      <arg name="people_model" value="$(arg people_model)"/>
      <arg name="object_model" value="$(arg object_model)"/>
    </include>
  </group>


  <node clear_params="true" if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
