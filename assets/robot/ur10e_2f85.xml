<!--
  irlbench UR10e + 2F-85-like parallel gripper + wrist RGB-D camera, for MuJoCo 2.2.2.

  Authored for irlbench from UR's published kinematics (UR10e DH: d1 0.1807, a2 -0.6127,
  a3 -0.57155, d4 0.17415, d5 0.11985, d6 0.11655 m), expressed with the same link frames
  as assets/robot/ur10e.urdf (the agent's copy of the kinematics): every body pos/quat
  below equals the URDF joint origin of the same name. Units: metres, radians, kg.

  Geometry is primitive (capsules, cylinders, boxes). Inertias are approximations from the
  published link masses; they only need to be plausible for a position-servoed arm.

  The file is loadable on its own (an empty cell); irlbench's world builder inserts the
  table, operator, scene camera and objects at the CELL marker in the worldbody.
-->
<mujoco model="irlbench_ur10e_2f85">
  <compiler angle="radian" autolimits="true"/>
  <!-- implicit: actuator damping (kv) is integrated implicitly; elliptic cones, Newton and
       impratio 10 keep grasps from slipping (MuJoCo's own advice for grasping). -->
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10"
          solver="Newton" iterations="50" tolerance="1e-10" gravity="0 0 -9.81"/>
  <size njmax="600" nconmax="200"/>
  <!-- extent pinned so depth's near/far planes are fixed: znear = 0.01 * 2 = 0.02 m,
       zfar = 2.5 * 2 = 5 m. -->
  <statistic extent="2" center="0.6 0 0.9"/>
  <visual>
    <global offwidth="640" offheight="360"/>
    <quality offsamples="0" shadowsize="0"/>
    <map znear="0.01" zfar="2.5"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.3 0.3 0.3" specular="0 0 0"/>
  </visual>

  <default>
    <default class="arm">
      <!-- arm links collide with the world (table, objects) but not with each other -->
      <geom contype="2" conaffinity="0" group="1" rgba="0.62 0.66 0.70 1"/>
      <joint damping="2" armature="0.5" frictionloss="0.5"/>
      <default class="wrist">
        <joint damping="0.5" armature="0.1" frictionloss="0.1"/>
      </default>
    </default>
    <default class="gripper">
      <geom contype="2" conaffinity="0" group="1" rgba="0.15 0.15 0.17 1"/>
      <default class="pad">
        <!-- priority 1: the pad's friction and condim win in every pad contact -->
        <geom priority="1" condim="4" friction="1.5 0.02 0.001" solref="0.004 1"
              solimp="0.95 0.99 0.001" rgba="0.85 0.45 0.10 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <light name="top" pos="0.7 0 2.5" dir="0 0 -1" directional="true" castshadow="false"
           diffuse="0.45 0.45 0.45" specular="0.1 0.1 0.1"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.35 0.36 0.38 1" contype="1" conaffinity="3"/>
    <!-- pedestal: the robot base is mounted at table-top height (0.75 m) -->
    <geom name="pedestal" type="cylinder" pos="0 0 0.37" size="0.09 0.37" rgba="0.25 0.25 0.28 1"
          contype="1" conaffinity="3"/>

    <!-- B: the robot base frame (URDF base_link) -->
    <body name="base_link" pos="0 0 0.75">
      <!-- base_link_inertia: UR's mounting rotation of pi about z, so that the arm at q = 0
           reaches along +x of base_link (towards the table) -->
      <body name="base_link_inertia" quat="0 0 0 1">
        <inertial pos="0 0 0.04" mass="4.0" diaginertia="0.0061 0.0061 0.0109"/>
        <geom class="arm" type="cylinder" pos="0 0 0.045" size="0.09 0.045"/>

        <body name="shoulder_link" pos="0 0 0.1807">
          <joint name="shoulder_pan_joint" class="arm" axis="0 0 1" range="-6.283185307179586 6.283185307179586"/>
          <inertial pos="0 0 0" mass="7.369" diaginertia="0.0315 0.0315 0.0219"/>
          <geom class="arm" type="cylinder" pos="0 0 0" size="0.075 0.08"/>

          <!-- origin rpy (pi/2, 0, 0) -->
          <body name="upper_arm_link" pos="0 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
            <joint name="shoulder_lift_joint" class="arm" axis="0 0 1" range="-6.283185307179586 6.283185307179586"/>
            <inertial pos="-0.3064 0 0.176" mass="13.051" diaginertia="0.0281 0.7707 0.7694"/>
            <geom class="arm" type="cylinder" pos="0 0 0.176" size="0.075 0.085"/>
            <geom class="arm" type="capsule" fromto="-0.06 0 0.176 -0.55 0 0.176" size="0.06"/>

            <body name="forearm_link" pos="-0.6127 0 0">
              <joint name="elbow_joint" class="arm" axis="0 0 1" range="-3.141592653589793 3.141592653589793"/>
              <inertial pos="-0.2858 0 0.04" mass="3.989" diaginertia="0.0079 0.1192 0.1182"/>
              <geom class="arm" type="cylinder" pos="0 0 0.045" size="0.06 0.07"/>
              <geom class="arm" type="capsule" fromto="-0.06 0 0.03 -0.52 0 0.03" size="0.045"/>

              <body name="wrist_1_link" pos="-0.57155 0 0.17415">
                <joint name="wrist_1_joint" class="wrist" axis="0 0 1" range="-6.283185307179586 6.283185307179586"/>
                <inertial pos="0 -0.01 0" mass="2.1" diaginertia="0.0040 0.0040 0.0035"/>
                <geom class="arm" type="cylinder" pos="0 0 -0.005" size="0.048 0.055"/>

                <!-- origin rpy (pi/2, 0, 0) -->
                <body name="wrist_2_link" pos="0 -0.11985 0" quat="0.7071067811865476 0.7071067811865476 0 0">
                  <joint name="wrist_2_joint" class="wrist" axis="0 0 1" range="-6.283185307179586 6.283185307179586"/>
                  <inertial pos="0 0.01 0" mass="1.98" diaginertia="0.0038 0.0038 0.0033"/>
                  <geom class="arm" type="cylinder" pos="0 0 0" size="0.046 0.05"/>

                  <!-- origin rpy (pi/2, pi, pi) = rotation of -pi/2 about x -->
                  <body name="wrist_3_link" pos="0 0.11655 0" quat="0.7071067811865476 -0.7071067811865476 0 0">
                    <joint name="wrist_3_joint" class="wrist" axis="0 0 1" range="-6.283185307179586 6.283185307179586"/>
                    <inertial pos="0 0 -0.026" mass="0.615" diaginertia="0.0007 0.0007 0.0010"/>
                    <geom class="arm" type="cylinder" pos="0 0 -0.02" size="0.045 0.02"/>
                    <!-- F: the flange (URDF flange, ROS tool0): z out of the flange -->
                    <site name="flange" pos="0 0 0" size="0.005" rgba="1 0 0 1" group="4"/>

                    <!-- 2F-85-like gripper: 85 mm stroke, one actuator, two coupled fingers -->
                    <body name="gripper" pos="0 0 0">
                      <inertial pos="0 0 0.05" mass="0.925" diaginertia="0.0015 0.0015 0.0010"/>
                      <geom class="gripper" name="gripper_coupling" type="cylinder" pos="0 0 0.008" size="0.038 0.008"/>
                      <geom class="gripper" name="gripper_housing" type="box" pos="0 0 0.05" size="0.066 0.032 0.034"/>
                      <!-- TCP: midway between the pad centres, 0.150 m along the flange z axis -->
                      <site name="tcp" pos="0 0 0.150" size="0.004" rgba="0 1 0 1" group="4"/>

                      <!-- wrist camera (D415-like) on the +y side of the housing, looking along the
                           tool axis. Its optical frame (OpenCV) has the flange's orientation;
                           MuJoCo cameras look along their -z, hence quat = rotation of pi about x.
                           Hand-eye X_FC = translation (0, 0.085, 0.06), identity rotation. -->
                      <geom class="gripper" name="wrist_camera_body" type="box" pos="0 0.085 0.045" size="0.0495 0.012 0.0115"
                            rgba="0.1 0.1 0.1 1"/>
                      <geom class="gripper" name="wrist_camera_bracket" type="box" pos="0 0.0555 0.045" size="0.02 0.018 0.008"/>
                      <camera name="wrist" pos="0 0.085 0.06" quat="0 1 0 0" fovy="42"/>

                      <!-- left finger (at -x of the tool frame) closes along +x -->
                      <body name="left_finger" pos="-0.0425 0 0.150">
                        <joint name="left_finger_joint" type="slide" axis="1 0 0" range="0 0.0425"
                               damping="5" armature="0.1"/>
                        <inertial pos="-0.008 0 -0.02" mass="0.05" diaginertia="1e-5 1e-5 1e-5"/>
                        <geom class="gripper" name="left_finger_link" type="box" pos="-0.009 0 -0.03" size="0.003 0.011 0.04"/>
                        <geom class="pad" name="left_pad" type="box" pos="-0.003 0 0" size="0.003 0.011 0.009"/>
                      </body>
                      <!-- right finger (at +x) closes along -x -->
                      <body name="right_finger" pos="0.0425 0 0.150">
                        <joint name="right_finger_joint" type="slide" axis="-1 0 0" range="0 0.0425"
                               damping="5" armature="0.1"/>
                        <inertial pos="0.008 0 -0.02" mass="0.05" diaginertia="1e-5 1e-5 1e-5"/>
                        <geom class="gripper" name="right_finger_link" type="box" pos="0.009 0 -0.03" size="0.003 0.011 0.04"/>
                        <geom class="pad" name="right_pad" type="box" pos="0.003 0 0" size="0.003 0.011 0.009"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <!-- CELL -->
  </worldbody>

  <tendon>
    <!-- mean finger travel: 0 = open (85 mm between pads), 0.0425 = closed -->
    <fixed name="finger_split">
      <joint joint="left_finger_joint" coef="0.5"/>
      <joint joint="right_finger_joint" coef="0.5"/>
    </fixed>
  </tendon>

  <equality>
    <joint name="fingers_coupled" joint1="right_finger_joint" joint2="left_finger_joint"
           polycoef="0 1 0 0 0" solref="0.005 1" solimp="0.95 0.99 0.001"/>
  </equality>

  <actuator>
    <!-- Position servos tau = kp (ctrl - q) - kv qdot, clipped to UR10e joint torques
         (330 / 330 / 150 / 54 / 54 / 54 N m). Gravity is compensated by the simulated robot
         controller (sim::World), as UR's firmware does. -->
    <general name="shoulder_pan" biastype="affine" joint="shoulder_pan_joint" gainprm="8000" biasprm="0 -8000 -600"
             ctrlrange="-6.283185307179586 6.283185307179586" forcerange="-330 330"/>
    <general name="shoulder_lift" biastype="affine" joint="shoulder_lift_joint" gainprm="8000" biasprm="0 -8000 -600"
             ctrlrange="-6.283185307179586 6.283185307179586" forcerange="-330 330"/>
    <general name="elbow" biastype="affine" joint="elbow_joint" gainprm="5000" biasprm="0 -5000 -300"
             ctrlrange="-3.141592653589793 3.141592653589793" forcerange="-150 150"/>
    <general name="wrist_1" biastype="affine" joint="wrist_1_joint" gainprm="1000" biasprm="0 -1000 -40"
             ctrlrange="-6.283185307179586 6.283185307179586" forcerange="-54 54"/>
    <general name="wrist_2" biastype="affine" joint="wrist_2_joint" gainprm="1000" biasprm="0 -1000 -40"
             ctrlrange="-6.283185307179586 6.283185307179586" forcerange="-54 54"/>
    <general name="wrist_3" biastype="affine" joint="wrist_3_joint" gainprm="1000" biasprm="0 -1000 -40"
             ctrlrange="-6.283185307179586 6.283185307179586" forcerange="-54 54"/>
    <!-- gripper: ctrl in [0, 1] is the closing fraction; target travel 0.0425 * ctrl.
         kp 20000 N/m saturates at 100 N on the tendon (50 N per finger) once the fingers are
         blocked by more than 5 mm, so the squeeze is nearly constant, as a 2F-85's is. -->
    <general name="gripper" biastype="affine" tendon="finger_split" gainprm="850" biasprm="0 -20000 -150"
             ctrlrange="0 1" forcerange="-100 100"/>
  </actuator>

  <contact>
    <exclude body1="gripper" body2="left_finger"/>
    <exclude body1="gripper" body2="right_finger"/>
  </contact>
</mujoco>
