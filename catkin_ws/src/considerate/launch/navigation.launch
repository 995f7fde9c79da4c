<launch>
  <!-- Navigation, included by sim.launch, pepper.launch and the navigation rostests: the map
       server, the localizer (amcl's interface: tf map -> odom, /amcl_pose, /particlecloud),
       move_base (action move_base, move_base_simple/goal for rviz's 2D Nav Goal, /cmd_vel) and,
       with simulator:=true, pepper_sim standing in for the robot (odom -> base_footprint, /scan,
       /odom, /base_pose_ground_truth; /clock speed_up times faster than real time when
       /use_sim_time is true).
         nav_backend:=considerate  this project's nodes (default)
         nav_backend:=ros          upstream map_server, amcl and move_base (navfn + DWA), built by
                                   ./setup.sh (catkin_ws/upstream/README.md), with the parameters
                                   of config/ros_nav/ (each one explained there)
         mapping:=true             SLAM instead of map server + amcl: our `slam` node (named
                                   slam_gmapping, its interface) or, with nav_backend:=ros,
                                   upstream slam_gmapping; the simulated world is still `world`
       A home is a path prefix (docs/new_home.md): HOME.yaml (the map), HOME_start.yaml (the
       robot's start pose in it, by amcl's names initial_pose_x/y/a), HOME_graph.yaml, ... -->
  <arg name="nav_backend" default="considerate"/>
  <arg name="mapping" default="false"/>
  <arg name="home" default="$(find considerate)/maps/household"/>
  <arg name="map" default="$(arg home).yaml"/>
  <arg name="start" default="$(arg home)_start.yaml"/>
  <!-- the simulator's world and where it puts the robot: the home itself unless the home's
       map was made by SLAM in a simulated world (then the map's frame is the start pose) -->
  <arg name="world" default="$(arg map)"/>
  <arg name="world_start" default="$(arg start)"/>
  <!-- start_x, start_y, start_yaw: override both start poses (empty: from the files) -->
  <arg name="start_x" default=""/>
  <arg name="start_y" default=""/>
  <arg name="start_yaw" default=""/>
  <!-- initial pose covariance (amcl's names); sim: the robot starts where pepper_sim puts it -->
  <arg name="initial_cov_xx" default="0.01"/>
  <arg name="initial_cov_yy" default="0.01"/>
  <arg name="initial_cov_aa" default="0.01"/>
  <arg name="speed_up" default="1.0"/>
  <!-- lockstep: the simulated clock steps only when amcl and move_base have answered each
       step (docs/ros.md, "Lockstep"); speed_up is then a cap (0: as fast as they answer).
       Only our nodes take part in the handshake: with nav_backend:=ros the clock runs free. -->
  <arg name="lockstep" default="false"/>
  <!-- the loop's members in the order they run within a step, a YAML list of node names
       (empty: [amcl, move_base], or [slam_gmapping, move_base] with mapping); a test node
       that steers on /cmd_vel itself joins the loop by being named here -->
  <arg name="lockstep_members" default=""/>
  <!-- members added after the default ones, a comma-separated list (sim.launch: explore) -->
  <arg name="lockstep_extra_members" default=""/>
  <arg name="_members" value="$(eval ('slam_gmapping, move_base' if mapping else 'amcl, move_base') + (', ' + lockstep_extra_members if lockstep_extra_members else ''))"/>
  <arg name="simulator" default="true"/>
  <!-- the simulator's noise (odometry, laser): another seed is another run of the same home;
       empty: pepper_sim's own default (1) -->
  <arg name="sim_seed" default=""/>

  <arg name="_considerate" value="$(eval nav_backend == 'considerate')"/>
  <arg name="_ros" value="$(eval nav_backend == 'ros')"/>
  <group unless="$(eval _considerate or _ros)">
    <node clear_params="true" pkg="considerate" type="nav_backend_must_be_considerate_or_ros" name="bad_nav_backend" required="true"/>
  </group>
  <param name="/lockstep" value="$(eval lockstep and _considerate)"/>
  <!-- every node clears its private parameters first (clear_params): a launch after another
       on the same master (mapping, then the day) must not inherit the last one's settings -->

  <node clear_params="true" if="$(arg simulator)" pkg="considerate" type="pepper_sim" name="pepper_sim" required="true" output="screen">
    <!-- the simulated world is read from the file: no wait for a map server (or SLAM) -->
    <param name="world" value="$(arg world)"/>
    <rosparam file="$(arg world_start)" command="load"/>
    <param if="$(eval start_x != '')" name="initial_pose_x" value="$(arg start_x)"/>
    <param if="$(eval start_y != '')" name="initial_pose_y" value="$(arg start_y)"/>
    <param if="$(eval start_yaw != '')" name="initial_pose_a" value="$(arg start_yaw)"/>
    <param name="speed_up" value="$(arg speed_up)"/>
    <param if="$(eval sim_seed != '')" name="seed" value="$(arg sim_seed)"/>
    <rosparam if="$(eval lockstep_members == '')" param="lockstep_members" subst_value="true">[$(arg _members)]</rosparam>
    <rosparam if="$(eval lockstep_members != '')" param="lockstep_members" subst_value="true">$(arg lockstep_members)</rosparam>
  </node>

  <!-- ============ nav_backend:=considerate ============ -->
  <group if="$(arg _considerate)">
    <node clear_params="true" if="$(arg mapping)" pkg="considerate" type="slam" name="slam_gmapping" required="true" output="screen">
      <rosparam file="$(find considerate)/config/slam.yaml" command="load"/>
    </node>
    <group unless="$(arg mapping)">
      <node clear_params="true" pkg="considerate" type="map_server" name="map_server" args="$(arg map)" required="true" output="screen">
        <param name="frame_id" value="map"/>
      </node>
      <node clear_params="true" pkg="considerate" type="localizer" name="amcl" required="true" output="screen">
        <rosparam file="$(arg start)" command="load"/>
        <param if="$(eval start_x != '')" name="initial_pose_x" value="$(arg start_x)"/>
        <param if="$(eval start_y != '')" name="initial_pose_y" value="$(arg start_y)"/>
        <param if="$(eval start_yaw != '')" name="initial_pose_a" value="$(arg start_yaw)"/>
        <param name="initial_cov_xx" value="$(arg initial_cov_xx)"/>
        <param name="initial_cov_yy" value="$(arg initial_cov_yy)"/>
        <param name="initial_cov_aa" value="$(arg initial_cov_aa)"/>
        <!-- global_localization spreads max_particles over the free space: with amcl's 5000 a
             20-seed kidnap loop (nav_bench) found the bedroom 15 of 20 times, with 10000 20 of 20
             (all rooms 120/140 -> 133/140). The filter shrinks back to a few hundred once it has
             converged (KLD); in lockstep the extra cost only slows the clock, it cannot change
             the outcome as it could on a free-running clock. -->
        <param name="max_particles" value="10000"/>
      </node>
    </group>
    <node clear_params="true" pkg="considerate" type="navigator" name="move_base" required="true" output="screen">
      <!-- with SLAM the map comes on the topic, and grows -->
      <param name="use_map_topic" value="$(arg mapping)"/>
    </node>
  </group>

  <!-- ============ nav_backend:=ros ============ -->
  <group if="$(arg _ros)">
    <group unless="$(arg mapping)">
      <node clear_params="true" pkg="map_server" type="map_server" name="map_server" args="$(arg map)" required="true" output="screen">
        <param name="frame_id" value="map"/>
      </node>
      <node clear_params="true" pkg="amcl" type="amcl" name="amcl" required="true" output="screen">
        <rosparam file="$(find considerate)/config/ros_nav/amcl.yaml" command="load"/>
        <rosparam file="$(arg start)" command="load"/>
        <param if="$(eval start_x != '')" name="initial_pose_x" value="$(arg start_x)"/>
        <param if="$(eval start_y != '')" name="initial_pose_y" value="$(arg start_y)"/>
        <param if="$(eval start_yaw != '')" name="initial_pose_a" value="$(arg start_yaw)"/>
        <param name="initial_cov_xx" value="$(arg initial_cov_xx)"/>
        <param name="initial_cov_yy" value="$(arg initial_cov_yy)"/>
        <param name="initial_cov_aa" value="$(arg initial_cov_aa)"/>
      </node>
    </group>
    <node clear_params="true" if="$(arg mapping)" pkg="gmapping" type="slam_gmapping" name="slam_gmapping" required="true" output="screen">
      <rosparam file="$(find considerate)/config/ros_nav/gmapping.yaml" command="load"/>
    </node>
    <node clear_params="true" pkg="move_base" type="move_base" name="move_base" required="true" output="screen">
      <rosparam file="$(find considerate)/config/ros_nav/move_base.yaml" command="load"/>
      <rosparam file="$(find considerate)/config/ros_nav/costmap_common.yaml" command="load" ns="global_costmap"/>
      <rosparam file="$(find considerate)/config/ros_nav/global_costmap.yaml" command="load" ns="global_costmap"/>
      <rosparam file="$(find considerate)/config/ros_nav/costmap_common.yaml" command="load" ns="local_costmap"/>
      <rosparam file="$(find considerate)/config/ros_nav/local_costmap.yaml" command="load" ns="local_costmap"/>
    </node>
  </group>
</launch>
