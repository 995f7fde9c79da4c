<launch>
  <!-- Replay a recorded run (sim.launch record:=FILE.bag) into rviz:
         roslaunch considerate replay.launch bag:=FILE.bag [rviz:=false] [rate:=1.0]
       The bag's own clock drives rviz; nothing else is started. demo.sh's replay mode checks
       the file first and names it in one line if it is not a readable bag. -->
  <arg name="bag"/>
  <arg name="rviz" default="true"/>
  <arg name="rate" default="1.0"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="rosbag" type="play" name="rosbag_play" args="--clock --rate $(arg rate) $(arg bag)" output="screen" required="true"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find considerate)/rviz/considerate.rviz"/>
</launch>
