<launch>
  <!-- Visual perception (thesis Section 3.2): Pepper's top/bottom/depth camera images and
       camera_info (naoqi_driver's names as pepper.launch remaps them) in; on /considerate/vision/:
       detections (BoundingBoxes), skeletons, people (location, identity, activity), image
       (annotated, for rviz) and status. Models come from scripts/fetch_models.sh (./setup.sh);
       without them the node stays up and reports seeing: false. docs/vision.md has the rest. -->
  <arg name="model_dir" default=""/>          <!-- empty: $CONSIDERATE_MODELS or ~/.cache/considerate/models -->
  <arg name="rooms" default="$(find considerate)/maps/household_rooms.yaml"/>
  <arg name="graph" default="$(find considerate)/maps/household_graph.yaml"/>
  <arg name="affordances" default="$(find considerate)/config/affordances.yaml"/>
  <arg name="threads" default="2"/>
  <arg name="self_instructions" default="true"/>
  <arg name="time_of_day" default=""/>       <!-- HH:MM for schedules; empty: the local clock -->
  <arg name="max_age" default="1.0"/>        <!-- older frames are skipped as stale (s) -->
  <arg name="debug_image_dir" default=""/>   <!-- privacy: no image is written unless this is set -->
  <!-- the model sets (docs/vision.md); empty: the node's defaults, multipose_refined and yolov3_tiny -->
  <arg name="people_model" default=""/>      <!-- multipose_refined, multipose_detector, movenet_multipose, yolo_movenet -->
  <arg name="object_model" default=""/>      <!-- yolov3_tiny, centernet -->
  <node clear_params="true" pkg="considerate" type="vision_perception" name="vision_perception" output="screen" respawn="true" respawn_delay="2">
    <param name="model_dir" value="$(arg model_dir)"/>
    <param name="rooms" value="$(arg rooms)"/>
    <param name="graph" value="$(arg graph)"/>
    <param name="affordances" value="$(arg affordances)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="self_instructions" value="$(arg self_instructions)"/>
    <param name="time_of_day" value="$(arg time_of_day)"/>
    <param name="max_age" value="$(arg max_age)"/>
    <param name="debug_image_dir" value="$(arg debug_image_dir)"/>
    <param if="$(eval people_model != '')" name="people_model" value="$(arg people_model)"/>
    <param if="$(eval object_model != '')" name="object_model" value="$(arg object_model)"/>
  </node>
</launch>
