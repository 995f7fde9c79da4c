<?xml version="1.0"?>
<!-- Pepper (SoftBank Robotics), written for Considerate from the published dimensions in
     the project's reference notes (joint offsets of pepper_description, Aldebaran specs):
     base_link 0.82 m above base_footprint at the zero pose, about 1.2 m tall, a ~0.48 m wide
     omnidirectional base on three ball wheels (radius 0.07 m).
     Root is base_footprint on the floor (REP 105: map -> odom -> base_footprint -> base_link),
     base_link fixed 0.82 m above it. On the real robot naoqi_driver broadcasts
     odom -> base_link; pepper.launch relays its odometry as odom -> base_footprint instead.
     The leg chain Hip/Pelvis/Tibia hangs below torso for the look. Primitive shapes only. -->
<robot name="pepper">
  <material name="white"><color rgba="0.95 0.95 0.95 1"/></material>
  <material name="grey"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.18 1"/></material>
  <material name="screen"><color rgba="0.1 0.3 0.6 1"/></material>

  <!-- ======== trunk ======== -->
  <link name="base_footprint"/>
  <link name="base_link"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0.82" rpy="0 0 0"/>
  </joint>
  <link name="torso">
    <visual>
      <origin xyz="-0.01 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.22 0.30 0.28"/></geometry>
      <material name="white"/>
    </visual>
    <visual> <!-- chest tablet -->
      <origin xyz="0.105 0 0.0" rpy="0 -0.2 0"/>
      <geometry><box size="0.02 0.25 0.17"/></geometry>
      <material name="screen"/>
    </visual>
    <visual> <!-- neck -->
      <origin xyz="-0.03 0 0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.05"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="base_link_fixedjoint" type="fixed">
    <parent link="base_link"/><child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ======== legs: torso -> Hip -> Pelvis -> Tibia (its lower end 0.334 m below Tibia, on the floor) ======== -->
  <link name="Hip">
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.12"/></geometry>
      <material name="white"/>
    </visual>
  </link>
  <joint name="HipRoll" type="revolute">
    <parent link="torso"/><child link="Hip"/>
    <origin xyz="2e-05 0 -0.139" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.514872" upper="0.514872" effort="100" velocity="2.27"/>
  </joint>
  <link name="Pelvis">
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.16"/></geometry>
      <material name="white"/>
    </visual>
  </link>
  <joint name="HipPitch" type="revolute">
    <parent link="Hip"/><child link="Pelvis"/>
    <origin xyz="0 0 -0.079" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.03847" upper="1.03847" effort="100" velocity="2.27"/>
  </joint>
  <link name="Tibia">
    <visual> <!-- lower leg -->
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.14" length="0.22"/></geometry>
      <material name="white"/>
    </visual>
    <visual> <!-- base skirt, floor + 0.03 .. floor + 0.35 -->
      <origin xyz="-0.02 0 -0.144" rpy="0 0 0"/>
      <geometry><cylinder radius="0.24" length="0.32"/></geometry>
      <material name="white"/>
    </visual>
    <visual> <!-- bumper ring -->
      <origin xyz="-0.02 0 -0.29" rpy="0 0 0"/>
      <geometry><cylinder radius="0.245" length="0.03"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="base_collision"> <!-- the bumper ring's disc over the skirt's height: navigation's footprint -->
      <origin xyz="-0.02 0 -0.144" rpy="0 0 0"/>
      <geometry><cylinder radius="0.245" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="KneePitch" type="revolute">
    <parent link="Pelvis"/><child link="Tibia"/>
    <origin xyz="0 0 -0.268" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.514872" upper="0.514872" effort="100" velocity="2.94"/>
  </joint>

  <!-- ======== three omnidirectional ball wheels (centres 0.07 m above the floor) ======== -->
  <link name="WheelFL_link">
    <visual><geometry><sphere radius="0.07"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="WheelFL" type="continuous">
    <parent link="Tibia"/><child link="WheelFL_link"/>
    <origin xyz="0.09 0.155 -0.264" rpy="0 0 1.07517"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="WheelFR_link">
    <visual><geometry><sphere radius="0.07"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="WheelFR" type="continuous">
    <parent link="Tibia"/><child link="WheelFR_link"/>
    <origin xyz="0.09 -0.155 -0.264" rpy="0 0 -1.07517"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="WheelB_link">
    <visual><geometry><sphere radius="0.07"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="WheelB" type="continuous">
    <parent link="Tibia"/><child link="WheelB_link"/>
    <origin xyz="-0.17 0 -0.264" rpy="0 0 3.14159265"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- ======== lasers: NAOqi projects them on the floor plane ======== -->
  <link name="SurroundingFrontLaser_frame"/>
  <joint name="SurroundingFrontLaser_sensor_fixedjoint" type="fixed">
    <parent link="Tibia"/><child link="SurroundingFrontLaser_frame"/>
    <origin xyz="0.0562 0 -0.334" rpy="0 0 0"/>
  </joint>
  <link name="SurroundingLeftLaser_frame"/>
  <joint name="SurroundingLeftLaser_sensor_fixedjoint" type="fixed">
    <parent link="Tibia"/><child link="SurroundingLeftLaser_frame"/>
    <origin xyz="-0.018 0.0899 -0.334" rpy="0 0 1.75728"/>
  </joint>
  <link name="SurroundingRightLaser_frame"/>
  <joint name="SurroundingRightLaser_sensor_fixedjoint" type="fixed">
    <parent link="Tibia"/><child link="SurroundingRightLaser_frame"/>
    <origin xyz="-0.018 -0.0899 -0.334" rpy="0 0 -1.75728"/>
  </joint>
  <!-- where the laser line generators physically sit (20 deg down) -->
  <link name="SurroundingFrontLaser_device_frame">
    <visual><geometry><box size="0.02 0.04 0.02"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="SurroundingFrontLaser_device_fixedjoint" type="fixed">
    <parent link="Tibia"/><child link="SurroundingFrontLaser_device_frame"/>
    <origin xyz="0.0562 0 -0.0692" rpy="0 0.349066 0"/>
  </joint>
  <link name="SonarFront_frame"/>
  <joint name="SonarFront_sensor_fixedjoint" type="fixed">
    <parent link="Tibia"/><child link="SonarFront_frame"/>
    <origin xyz="0.2 0 -0.25" rpy="0 0 0"/>
  </joint>
  <link name="SonarBack_frame"/>
  <joint name="SonarBack_sensor_fixedjoint" type="fixed">
    <parent link="Tibia"/><child link="SonarBack_frame"/>
    <origin xyz="-0.25 0 -0.22" rpy="0 0 3.14159265"/>
  </joint>

  <!-- ======== head and cameras ======== -->
  <link name="Neck"/>
  <joint name="HeadYaw" type="revolute">
    <parent link="torso"/><child link="Neck"/>
    <origin xyz="-0.038 0 0.1699" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.08567" upper="2.08567" effort="100" velocity="7.33"/>
  </joint>
  <link name="Head">
    <visual>
      <origin xyz="0.0 0 0.1" rpy="0 0 0"/>
      <geometry><sphere radius="0.12"/></geometry>
      <material name="white"/>
    </visual>
    <visual> <!-- eyes -->
      <origin xyz="0.108 0.04 0.1" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.018" length="0.01"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.108 -0.04 0.1" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.018" length="0.01"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="HeadPitch" type="revolute">
    <parent link="Neck"/><child link="Head"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.706858" upper="0.637045" effort="100" velocity="9.22"/>
  </joint>
  <link name="CameraTop_frame"/>
  <joint name="CameraTop_sensor_fixedjoint" type="fixed">
    <parent link="Head"/><child link="CameraTop_frame"/>
    <origin xyz="0.08601 0 0.16284" rpy="0 0 0"/>
  </joint>
  <link name="CameraTop_optical_frame"/>
  <joint name="CameraTop_optical_frame_fixedjoint" type="fixed">
    <parent link="CameraTop_frame"/><child link="CameraTop_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>
  <link name="CameraBottom_frame"/>
  <joint name="CameraBottom_sensor_fixedjoint" type="fixed">
    <parent link="Head"/><child link="CameraBottom_frame"/>
    <origin xyz="0.09262 0 0.06177" rpy="0 0.698132 0"/>
  </joint>
  <link name="CameraBottom_optical_frame"/>
  <joint name="CameraBottom_optical_frame_fixedjoint" type="fixed">
    <parent link="CameraBottom_frame"/><child link="CameraBottom_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>
  <link name="CameraDepth_frame"/>
  <joint name="CameraDepth_sensor_fixedjoint" type="fixed">
    <parent link="Head"/><child link="CameraDepth_frame"/>
    <origin xyz="0.05138 0.039 0.1194" rpy="0 0 0"/>
  </joint>
  <link name="CameraDepth_optical_frame"/>
  <joint name="CameraDepth_optical_frame_fixedjoint" type="fixed">
    <parent link="CameraDepth_frame"/><child link="CameraDepth_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>

  <!-- ======== arms (shoulder pitch joints; the rest of each arm is rigid here) ======== -->
  <link name="LShoulder">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="white"/>
    </visual>
    <visual> <!-- upper arm, hanging down -->
      <origin xyz="0 0.01 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
      <material name="white"/>
    </visual>
  </link>
  <joint name="LShoulderPitch" type="revolute">
    <parent link="torso"/><child link="LShoulder"/>
    <origin xyz="-0.057 0.14974 0.08682" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.08567" upper="2.08567" effort="100" velocity="7.33"/>
  </joint>
  <link name="LForeArm">
    <visual>
      <origin xyz="0.02 0 -0.09" rpy="0 -0.25 0"/>
      <geometry><cylinder radius="0.033" length="0.18"/></geometry>
      <material name="white"/>
    </visual>
    <visual> <!-- hand -->
      <origin xyz="0.05 0 -0.2" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="LElbow_fixedjoint" type="fixed">
    <parent link="LShoulder"/><child link="LForeArm"/>
    <origin xyz="0 0.01 -0.19" rpy="0 0 0"/>
  </joint>
  <link name="RShoulder">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 -0.01 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
      <material name="white"/>
    </visual>
  </link>
  <joint name="RShoulderPitch" type="revolute">
    <parent link="torso"/><child link="RShoulder"/>
    <origin xyz="-0.057 -0.14974 0.08682" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.08567" upper="2.08567" effort="100" velocity="7.33"/>
  </joint>
  <link name="RForeArm">
    <visual>
      <origin xyz="0.02 0 -0.09" rpy="0 -0.25 0"/>
      <geometry><cylinder radius="0.033" length="0.18"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.05 0 -0.2" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="RElbow_fixedjoint" type="fixed">
    <parent link="RShoulder"/><child link="RForeArm"/>
    <origin xyz="0 -0.01 -0.19" rpy="0 0 0"/>
  </joint>
</robot>
