<?xml version="1.0"?>
<!--
  irlbench UR10e: the agent's own copy of the robot's kinematics (its prior knowledge).
  Same link frames as assets/robot/ur10e_2f85.xml (MuJoCo); authored from UR's published
  UR10e kinematics (d1 0.1807, a2 -0.6127, a3 -0.57155, d4 0.17415, d5 0.11985,
  d6 0.11655 m) and joint limits (position ±2π, elbow ±π; velocity 120°/s for the base and
  shoulder, 180°/s for the others; torque 330 / 330 / 150 / 54 / 54 / 54 N m).

  Fixed frames the agent knows besides the arm: flange (= ROS tool0), tcp (the 2F-85's
  tool-centre point, 0.150 m along the flange z axis) and wrist_camera_optical (the wrist
  camera's OpenCV optical frame: hand-eye calibration X_FC).
-->
<robot name="irlbench_ur10e">
  <link name="base_link"/>
  <link name="base_link_inertia">
    <inertial><origin xyz="0 0 0.04"/><mass value="4.0"/><inertia ixx="0.0061" iyy="0.0061" izz="0.0109" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="shoulder_link">
    <inertial><origin xyz="0 0 0"/><mass value="7.369"/><inertia ixx="0.0315" iyy="0.0315" izz="0.0219" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="upper_arm_link">
    <inertial><origin xyz="-0.3064 0 0.176"/><mass value="13.051"/><inertia ixx="0.0281" iyy="0.7707" izz="0.7694" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="forearm_link">
    <inertial><origin xyz="-0.2858 0 0.04"/><mass value="3.989"/><inertia ixx="0.0079" iyy="0.1192" izz="0.1182" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="wrist_1_link">
    <inertial><origin xyz="0 -0.01 0"/><mass value="2.1"/><inertia ixx="0.004" iyy="0.004" izz="0.0035" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="wrist_2_link">
    <inertial><origin xyz="0 0.01 0"/><mass value="1.98"/><inertia ixx="0.0038" iyy="0.0038" izz="0.0033" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="wrist_3_link">
    <inertial><origin xyz="0 0 -0.026"/><mass value="0.615"/><inertia ixx="0.0007" iyy="0.0007" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="flange"/>
  <link name="tcp"/>
  <link name="wrist_camera_optical"/>

  <joint name="base_link-base_link_inertia" type="fixed">
    <parent link="base_link"/><child link="base_link_inertia"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link_inertia"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1807" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.0943951023931953"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.0943951023931953"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.6127 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.57155 0 0.17415" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="54" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 -0.11985 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="54" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0.11655 0" rpy="1.5707963267948966 3.141592653589793 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="54" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_3-flange" type="fixed">
    <parent link="wrist_3_link"/><child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="flange-tcp" type="fixed">
    <parent link="flange"/><child link="tcp"/>
    <origin xyz="0 0 0.150" rpy="0 0 0"/>
  </joint>
  <joint name="flange-wrist_camera_optical" type="fixed">
    <parent link="flange"/><child link="wrist_camera_optical"/>
    <origin xyz="0 0.085 0.06" rpy="0 0 0"/>
  </joint>
</robot>
