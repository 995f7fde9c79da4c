<launch>
  <!-- Navigation (issue 3) on the household map, included by sim.launch and the navigation
       rostests: pepper_sim stands in for the robot (odom -> base_footprint, /scan, /odom,
       /base_pose_ground_truth; /clock speed_up times faster than real time when
       /use_sim_time is true), localizer runs as amcl (tf map -> odom, /amcl_pose,
       /particlecloud) and navigator as move_base (action move_base, move_base_simple/goal
       for rviz's 2D Nav Goal, /cmd_vel). A map_server must serve static_map. -->
  <arg name="start_x" default="4.6"/>
  <arg name="start_y" default="7.1"/>
  <arg name="start_yaw" default="3.14159"/>
  <!-- initial pose covariance (amcl's names); sim: the robot starts where pepper_sim puts it -->
  <arg name="initial_cov_xx" default="0.01"/>
  <arg name="initial_cov_yy" default="0.01"/>
  <arg name="initial_cov_aa" default="0.01"/>
  <arg name="speed_up" default="1.0"/>
  <!-- lockstep: the simulated clock steps only when amcl and move_base have answered each
       step (docs/ros.md, "Lockstep"); speed_up is then a cap (0: as fast as they answer) -->
  <arg name="lockstep" default="false"/>
  <param name="/lockstep" value="$(arg lockstep)"/>
  <arg name="simulator" default="true"/>
  <node if="$(arg simulator)" pkg="considerate" type="pepper_sim" name="pepper_sim" required="true" output="screen">
    <param name="initial_pose_x" value="$(arg start_x)"/>
    <param name="initial_pose_y" value="$(arg start_y)"/>
    <param name="initial_pose_a" value="$(arg start_yaw)"/>
    <param name="speed_up" value="$(arg speed_up)"/>
  </node>
  <node pkg="considerate" type="localizer" name="amcl" required="true" output="screen">
    <param name="initial_pose_x" value="$(arg start_x)"/>
    <param name="initial_pose_y" value="$(arg start_y)"/>
    <param name="initial_pose_a" value="$(arg start_yaw)"/>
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
  <node pkg="considerate" type="navigator" name="move_base" required="true" output="screen"/>
</launch>
