<launch>
  <!-- Name and place a home's nodes in rviz (docs/new_home.md): the home's map, the graph
       editor and rviz. Select rviz's "Publish Point" tool, click near a node to select it and
       click again where it should go; click elsewhere to add a node. Name or delete nodes with
         rostopic pub -1 /graph_editor/command std_msgs/String "name 3 kitchen"
         rostopic pub -1 /graph_editor/command std_msgs/String "delete 4"
       and read the answers with `rostopic echo /graph_editor/feedback`. Each change is checked
       against the map and saved to HOME_graph.yaml and HOME_rooms.yaml at once.
         roslaunch considerate graph_editor.launch home:=$HOME/homes/flat -->
  <arg name="home"/>
  <arg name="map" default="$(arg home).yaml"/>
  <arg name="graph" default="$(arg home)_graph.yaml"/>
  <arg name="rooms" default="$(arg home)_rooms.yaml"/>
  <arg name="start" default="$(arg home)_start.yaml"/>
  <arg name="rviz" default="true"/>
  <node clear_params="true" pkg="considerate" type="map_server" name="map_server" args="$(arg map)" required="true" output="screen">
    <param name="frame_id" value="map"/>
  </node>
  <node clear_params="true" pkg="considerate" type="graph_editor" name="graph_editor" required="true" output="screen">
    <param name="map" value="$(arg map)"/>
    <param name="graph" value="$(arg graph)"/>
    <param name="rooms" value="$(arg rooms)"/>
    <param name="start" value="$(arg start)"/>
  </node>
  <node clear_params="true" if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find considerate)/rviz/considerate.rviz"/>
</launch>
