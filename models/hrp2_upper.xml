<!--
  HRP-2 upper body (waist fixed to the world) for odori.

  No official HRP-2 model is public; every number comes from the public figures
  collected in ../shared/hrp2/PARAMETERS.md, whose sources are:
    [JSK]  start-jsk/rtmros_tutorials HRP2JSKNTS_customHEAD.urdf: kinematics, masses,
           COMs, inertias, velocity and effort limits, ranges.
    [NO14] stack-of-tasks/sot-torque-control robot_data_test.py: the ranges JSK lacks
           (neck pitch, wrist yaw, hand).
    [H4C]  isri-aist/hrp4c_description HRP4Cmain.wrl: reflected rotor inertias (armature).
    [PD]   start-jsk/rtmros_tutorials HRP2JSKNTS.PDgain.dat: servo gains.
    [ADP]  andreadelprete/sot-torque-control balance_ctrl_conf.py: gear ratios.
  models/README.md says where each number went and what was simplified.

  Conventions:
  - Angles in radians, timestep 1 ms. All joint origins have zero rotation, so
    every link frame is parallel to the world in the zero pose (x forward, y left,
    z up); the arms hang straight down in the zero pose.
  - Joint numbering is the standard HRP-2 arm (no wrist roll): JOINT0 shoulder
    pitch, 1 shoulder roll, 2 shoulder yaw, 3 elbow pitch, 4 wrist yaw,
    5 wrist pitch, 6 hand (gripper). JSK counts its wrist roll as JOINT5; that
    link's mass is merged into the wrist yaw link RARM_LINK4 / LARM_LINK4.
  - Per-joint limits live in the model: joint user data is
    "velocity_limit [rad/s] effort_limit [N m]" (nuser_jnt = 2); the effort limit is
    also the position actuator's forcerange.
  - Every joint role (armature, damping = servo D gain, kp, limits) is set in ONE
    default class below; joints and actuators only name their class.
-->
<mujoco model="hrp2_upper">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false"/>
  <option timestep="0.001"/>
  <size nuser_jnt="2"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>
  <statistic center="0 0 1.15" extent="1.1"/>

  <default>
    <joint limited="true"/>
    <position ctrllimited="true" forcelimited="true"/>
    <geom contype="1" conaffinity="1" condim="3"/>
    <site group="4" rgba="1 0.2 0.2 1"/>
    <!-- joint roles. armature = reflected rotor inertia [kg m^2] ([H4C] by role; chest
         like shoulder pitch, neck and hand like wrist). damping = servo D gain [PD]
         [N m s/rad] (MuJoCo 2.2 position actuators have no kv). kp = servo P gain [PD]
         [N m/rad]. user = velocity limit [rad/s], effort limit [N m] [JSK];
         forcerange = effort limit. -->
    <default class="chest_yaw">
      <joint axis="0 0 1" armature="1.5525" damping="500" user="4.40217 151.8"/>
      <position kp="8000" forcerange="-151.8 151.8"/>
    </default>
    <default class="chest_pitch">
      <joint axis="0 1 0" armature="1.5525" damping="500" user="2.3963 278.9"/>
      <position kp="13080" forcerange="-278.9 278.9"/>
    </default>
    <default class="neck_yaw">
      <joint axis="0 0 1" armature="0.027625" damping="100" user="6.87679 9.6"/>
      <position kp="1320" forcerange="-9.6 9.6"/>
    </default>
    <default class="neck_pitch">
      <joint axis="0 1 0" armature="0.027625" damping="100" user="6.87679 9.6"/>
      <position kp="1320" forcerange="-9.6 9.6"/>
    </default>
    <default class="shoulder_pitch">
      <joint axis="0 1 0" armature="1.5525" damping="100" user="4.17044 160.3"/>
      <position kp="5400" forcerange="-160.3 160.3"/>
    </default>
    <default class="shoulder_roll">
      <joint axis="1 0 0" armature="0.15625" damping="100" user="2.4192 100.4"/>
      <position kp="5550" forcerange="-100.4 100.4"/>
    </default>
    <default class="shoulder_yaw">
      <joint axis="0 0 1" armature="0.01628" damping="100" user="4.15699 48.7"/>
      <position kp="430" forcerange="-48.7 48.7"/>
    </default>
    <default class="elbow">
      <joint axis="0 1 0" armature="0.225" damping="100" user="2.23776 108.5"/>
      <position kp="8700" forcerange="-108.5 108.5"/>
    </default>
    <default class="wrist_yaw">
      <joint axis="0 0 1" armature="0.027625" damping="100" user="4.72794 13.9"/>
      <position kp="1400" forcerange="-13.9 13.9"/>
    </default>
    <default class="wrist_pitch">
      <joint axis="0 1 0" armature="0.027625" damping="100" user="2.77088 16.02"/>
      <position kp="1870" forcerange="-16.02 16.02"/>
    </default>
    <!-- [PD] gives the gripper 0/0, which leaves it limp; odori deviates with a small,
         critically damped servo (kp 200, kd 5). -->
    <default class="hand">
      <joint axis="1 0 0" armature="0.027625" damping="5" user="4.72794 13.9"/>
      <position kp="200" forcerange="-13.9 13.9"/>
    </default>
    <!-- geometry: white shell and silver joint covers collide; blue accents are visual only -->
    <default class="shell">
      <geom material="shell"/>
    </default>
    <default class="joint_cover">
      <geom material="silver"/>
    </default>
    <default class="accent">
      <geom material="blue" contype="0" conaffinity="0" group="1"/>
    </default>
  </default>

  <asset>
    <material name="shell" rgba="0.93 0.93 0.95 1" specular="0.5" shininess="0.6"/>
    <material name="silver" rgba="0.68 0.70 0.74 1" specular="0.8" shininess="0.8" reflectance="0.1"/>
    <material name="blue" rgba="0.10 0.28 0.75 1" specular="0.4" shininess="0.5"/>
    <material name="visor" rgba="0.08 0.08 0.10 1" specular="0.9" shininess="0.9"/>
  </asset>

  <worldbody>
    <!-- waist, welded to the world; 0.707 m puts the head top at HRP-2's 1.54 m height -->
    <body name="BODY" pos="0 0 0.707">
      <inertial pos="-0.0143514 0 0.220077" mass="15.0295" fullinertia="0.161026 0.09528 0.191914 0 0.000706962 0"/>
      <geom name="waist" class="shell" type="box" size="0.1 0.125 0.09" pos="-0.01 0 0.14"/>
      <geom name="hip" class="joint_cover" type="box" size="0.08 0.11 0.04" pos="0 0 0.02"/>
      <geom class="accent" type="box" size="0.001 0.08 0.03" pos="0.091 0 0.15"/>
      <body name="CHEST_LINK0" pos="0.032 0 0.3507">
        <inertial pos="-0.0158016 0.00529544 -0.0251963" mass="0.786369" fullinertia="0.00181617 0.00185079 0.00233207 -7.322e-05 -0.00027731 -0.00010749"/>
        <joint name="CHEST_JOINT0" class="chest_yaw" range="-0.785398 0.785398"/>
        <geom name="belly" class="joint_cover" type="cylinder" size="0.075 0.05" pos="-0.02 0 -0.06"/>
        <body name="CHEST_LINK1">
          <inertial pos="-0.0290496 0.00716411 0.121025" mass="11.5246" fullinertia="0.160476 0.136846 0.181669 -0.00135932 -0.00414493 0.00388036"/>
          <joint name="CHEST_JOINT1" class="chest_pitch" range="-0.0872665 1.0472"/>
          <geom name="chest" class="shell" type="box" size="0.12 0.165 0.13" pos="-0.03 0 0.15"/>
          <geom name="backpack" class="joint_cover" type="box" size="0.04 0.13 0.11" pos="-0.185 0 0.15"/>
          <geom class="accent" type="box" size="0.002 0.1 0.06" pos="0.09 0 0.19"/>
          <geom class="accent" type="box" size="0.002 0.04 0.03" pos="0.09 0 0.07"/>
          <body name="HEAD_LINK0" pos="-0.007 0 0.2973">
            <inertial pos="-0.00090801 0.00274824 -0.00825901" mass="0.362181" fullinertia="0.00038285 0.00021609 0.0003473 -5.2e-07 2.24e-06 -7.26e-06"/>
            <joint name="HEAD_JOINT0" class="neck_yaw" range="-0.785398 0.785398"/>
            <geom name="neck" class="joint_cover" type="cylinder" size="0.035 0.02"/>
            <body name="HEAD_LINK1">
              <inertial pos="0.00900923 -0.00054084 0.0888815" mass="0.921545" fullinertia="0.00393357 0.00413822 0.00524469 4.68e-06 7.928e-05 -9.051e-05"/>
              <joint name="HEAD_JOINT1" class="neck_pitch" range="-0.523599 0.785398"/>
              <geom name="head" class="shell" type="box" size="0.085 0.075 0.085" pos="0.01 0 0.1"/>
              <geom name="visor" type="box" size="0.006 0.062 0.03" pos="0.097 0 0.115" material="visor" contype="0" conaffinity="0" group="1"/>
              <geom class="accent" type="cylinder" size="0.03 0.004" pos="0 0.076 0.1" zaxis="0 1 0"/>
              <geom class="accent" type="cylinder" size="0.03 0.004" pos="0 -0.076 0.1" zaxis="0 1 0"/>
            </body>
          </body>
          <!-- right arm: [JSK] kinematics and inertias, standard HRP-2 numbering -->
          <body name="RARM_LINK0" pos="0.008 -0.28 0.181">
            <inertial pos="-0.00989448 0.0464526 -0.00015316" mass="0.810076" fullinertia="0.00221115 0.00184189 0.00344772 -0.00030424 1.47e-06 4.667e-05"/>
            <joint name="RARM_JOINT0" class="shoulder_pitch" range="-3.14159 1.0472"/>
            <geom name="RARM_shoulder_housing" class="shell" type="cylinder" size="0.052 0.045" pos="0 0.045 0" zaxis="0 1 0"/>
            <geom class="accent" type="cylinder" size="0.053 0.004" pos="0 -0.002 0" zaxis="0 1 0"/>
            <body name="RARM_LINK1">
              <inertial pos="-0.0105646 -0.0120429 -0.00948156" mass="1.03448" fullinertia="0.00122098 0.00172216 0.00161319 0.00028119 9.407e-05 0.00012041"/>
              <joint name="RARM_JOINT1" class="shoulder_roll" range="-1.65806 0.174533"/>
              <geom name="RARM_shoulder" class="joint_cover" type="sphere" size="0.058"/>
              <body name="RARM_LINK2">
                <inertial pos="-0.00543072 -0.00479797 -0.166872" mass="1.59929" fullinertia="0.00973049 0.00970372 0.00135331 -5.13304e-05 -0.000199167 0.000137469"/>
                <joint name="RARM_JOINT2" class="shoulder_yaw" range="-1.6057 1.6057"/>
                <geom name="RARM_upper_arm" class="shell" type="capsule" size="0.048" fromto="0 0 -0.075 0 0 -0.19"/>
                <geom class="accent" type="cylinder" size="0.0495 0.012" pos="0 0 -0.09"/>
                <body name="RARM_LINK3" pos="0 0 -0.25">
                  <inertial pos="-9.27e-06 -0.0161684 -0.0627015" mass="0.77725" fullinertia="0.00232668 0.00212476 0.00056363 7e-08 -3.1e-07 0.00015097"/>
                  <joint name="RARM_JOINT3" class="elbow" range="-2.3911 0.0349066"/>
                  <geom name="RARM_elbow" class="joint_cover" type="cylinder" size="0.045 0.042" zaxis="0 1 0"/>
                  <geom name="RARM_forearm" class="shell" type="capsule" size="0.04" fromto="0 0 -0.07 0 0 -0.19"/>
                  <body name="RARM_LINK4" pos="0 0 -0.25">
                    <!-- wrist yaw link: [JSK] RARM_LINK4 merged with the JSK wrist-roll link (models/README.md) -->
                    <inertial pos="-0.0013856015 -0.0010482359 0.015820296" mass="0.78931" fullinertia="0.001664225 0.0019333105 0.00067161579 9.8440062e-07 -2.591087e-05 -8.2027593e-06"/>
                    <joint name="RARM_JOINT4" class="wrist_yaw" range="-1.6057 1.6057"/>
                    <geom name="RARM_wrist" class="joint_cover" type="cylinder" size="0.034 0.032" zaxis="0 1 0"/>
                    <body name="RARM_LINK5">
                      <!-- wrist pitch link = hand ([JSK] RARM_LINK6); its origin is the wrist point -->
                      <inertial pos="0.00067085 -0.00738842 -0.085722" mass="1.33256" fullinertia="0.00227076 0.00214173 0.00067255 -6.3e-07 3.217e-05 3.72e-06"/>
                      <joint name="RARM_JOINT5" class="wrist_pitch" range="-1.6057 1.6057"/>
                      <site name="RARM_wrist_point" size="0.01"/>
                      <geom name="RARM_palm" class="shell" type="box" size="0.028 0.04 0.05" pos="0 -0.008 -0.085"/>
                      <geom class="accent" type="box" size="0.0285 0.0405 0.008" pos="0 -0.008 -0.05"/>
                      <body name="RARM_LINK6" pos="0 0.0169 -0.114">
                        <!-- gripper finger: mass from [JSK], COM and inertia of a 24x20x70 mm solid box (simplified) -->
                        <inertial pos="0 0 -0.035" mass="0.3293" fullinertia="0.000145440833 0.000150270567 2.67830667e-05 0 0 0"/>
                        <joint name="RARM_JOINT6" class="hand" range="-1.0 1.0"/>
                        <geom name="RARM_finger" class="joint_cover" type="box" size="0.012 0.01 0.035" pos="0 0 -0.04"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <!-- left arm: mirror of the right arm in y (COM y, ixy, iyz, roll range) -->
          <body name="LARM_LINK0" pos="0.008 0.28 0.181">
            <inertial pos="-0.00989448 -0.0464526 -0.00015316" mass="0.810076" fullinertia="0.00221115 0.00184189 0.00344772 0.00030424 1.47e-06 -4.667e-05"/>
            <joint name="LARM_JOINT0" class="shoulder_pitch" range="-3.14159 1.0472"/>
            <geom name="LARM_shoulder_housing" class="shell" type="cylinder" size="0.052 0.045" pos="0 -0.045 0" zaxis="0 1 0"/>
            <geom class="accent" type="cylinder" size="0.053 0.004" pos="0 0.002 0" zaxis="0 1 0"/>
            <body name="LARM_LINK1">
              <inertial pos="-0.0105646 0.0120429 -0.00948156" mass="1.03448" fullinertia="0.00122098 0.00172216 0.00161319 -0.00028119 9.407e-05 -0.00012041"/>
              <joint name="LARM_JOINT1" class="shoulder_roll" range="-0.174533 1.65806"/>
              <geom name="LARM_shoulder" class="joint_cover" type="sphere" size="0.058"/>
              <body name="LARM_LINK2">
                <inertial pos="-0.00543072 0.00479797 -0.166872" mass="1.59929" fullinertia="0.00973049 0.00970372 0.00135331 5.13304e-05 -0.000199167 -0.000137469"/>
                <joint name="LARM_JOINT2" class="shoulder_yaw" range="-1.6057 1.6057"/>
                <geom name="LARM_upper_arm" class="shell" type="capsule" size="0.048" fromto="0 0 -0.075 0 0 -0.19"/>
                <geom class="accent" type="cylinder" size="0.0495 0.012" pos="0 0 -0.09"/>
                <body name="LARM_LINK3" pos="0 0 -0.25">
                  <inertial pos="-9.27e-06 0.0161684 -0.0627015" mass="0.77725" fullinertia="0.00232668 0.00212476 0.00056363 -7e-08 -3.1e-07 -0.00015097"/>
                  <joint name="LARM_JOINT3" class="elbow" range="-2.3911 0.0349066"/>
                  <geom name="LARM_elbow" class="joint_cover" type="cylinder" size="0.045 0.042" zaxis="0 1 0"/>
                  <geom name="LARM_forearm" class="shell" type="capsule" size="0.04" fromto="0 0 -0.07 0 0 -0.19"/>
                  <body name="LARM_LINK4" pos="0 0 -0.25">
                    <!-- wrist yaw link: [JSK] RARM_LINK4 merged with the JSK wrist-roll link (models/README.md) -->
                    <inertial pos="-0.0013856015 0.0010482359 0.015820296" mass="0.78931" fullinertia="0.001664225 0.0019333105 0.00067161579 -9.8440062e-07 -2.591087e-05 8.2027593e-06"/>
                    <joint name="LARM_JOINT4" class="wrist_yaw" range="-1.6057 1.6057"/>
                    <geom name="LARM_wrist" class="joint_cover" type="cylinder" size="0.034 0.032" zaxis="0 1 0"/>
                    <body name="LARM_LINK5">
                      <!-- wrist pitch link = hand ([JSK] RARM_LINK6); its origin is the wrist point -->
                      <inertial pos="0.00067085 0.00738842 -0.085722" mass="1.33256" fullinertia="0.00227076 0.00214173 0.00067255 6.3e-07 3.217e-05 -3.72e-06"/>
                      <joint name="LARM_JOINT5" class="wrist_pitch" range="-1.6057 1.6057"/>
                      <site name="LARM_wrist_point" size="0.01"/>
                      <geom name="LARM_palm" class="shell" type="box" size="0.028 0.04 0.05" pos="0 0.008 -0.085"/>
                      <geom class="accent" type="box" size="0.0285 0.0405 0.008" pos="0 0.008 -0.05"/>
                      <body name="LARM_LINK6" pos="0 -0.0169 -0.114">
                        <!-- gripper finger: mass from [JSK], COM and inertia of a 24x20x70 mm solid box (simplified) -->
                        <inertial pos="0 0 -0.035" mass="0.3293" fullinertia="0.000145440833 0.000150270567 2.67830667e-05 0 0 0"/>
                        <joint name="LARM_JOINT6" class="hand" range="-1.0 1.0"/>
                        <geom name="LARM_finger" class="joint_cover" type="box" size="0.012 0.01 0.035" pos="0 0 -0.04"/>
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
  </worldbody>

  <!-- contacts MuJoCo's parent-child filter does not remove: links that overlap by
       construction or whose real shapes clear each other (models/README.md) -->
  <contact>
    <exclude body1="BODY" body2="CHEST_LINK1"/>
    <exclude body1="CHEST_LINK1" body2="HEAD_LINK1"/>
    <exclude body1="RARM_LINK0" body2="RARM_LINK2"/>
    <exclude body1="LARM_LINK0" body2="LARM_LINK2"/>
  </contact>

  <!-- one position servo per joint, in joint order; ctrlrange = joint range -->
  <actuator>
    <position name="CHEST_JOINT0" joint="CHEST_JOINT0" class="chest_yaw" ctrlrange="-0.785398 0.785398"/>
    <position name="CHEST_JOINT1" joint="CHEST_JOINT1" class="chest_pitch" ctrlrange="-0.0872665 1.0472"/>
    <position name="HEAD_JOINT0" joint="HEAD_JOINT0" class="neck_yaw" ctrlrange="-0.785398 0.785398"/>
    <position name="HEAD_JOINT1" joint="HEAD_JOINT1" class="neck_pitch" ctrlrange="-0.523599 0.785398"/>
    <position name="RARM_JOINT0" joint="RARM_JOINT0" class="shoulder_pitch" ctrlrange="-3.14159 1.0472"/>
    <position name="RARM_JOINT1" joint="RARM_JOINT1" class="shoulder_roll" ctrlrange="-1.65806 0.174533"/>
    <position name="RARM_JOINT2" joint="RARM_JOINT2" class="shoulder_yaw" ctrlrange="-1.6057 1.6057"/>
    <position name="RARM_JOINT3" joint="RARM_JOINT3" class="elbow" ctrlrange="-2.3911 0.0349066"/>
    <position name="RARM_JOINT4" joint="RARM_JOINT4" class="wrist_yaw" ctrlrange="-1.6057 1.6057"/>
    <position name="RARM_JOINT5" joint="RARM_JOINT5" class="wrist_pitch" ctrlrange="-1.6057 1.6057"/>
    <position name="RARM_JOINT6" joint="RARM_JOINT6" class="hand" ctrlrange="-1.0 1.0"/>
    <position name="LARM_JOINT0" joint="LARM_JOINT0" class="shoulder_pitch" ctrlrange="-3.14159 1.0472"/>
    <position name="LARM_JOINT1" joint="LARM_JOINT1" class="shoulder_roll" ctrlrange="-0.174533 1.65806"/>
    <position name="LARM_JOINT2" joint="LARM_JOINT2" class="shoulder_yaw" ctrlrange="-1.6057 1.6057"/>
    <position name="LARM_JOINT3" joint="LARM_JOINT3" class="elbow" ctrlrange="-2.3911 0.0349066"/>
    <position name="LARM_JOINT4" joint="LARM_JOINT4" class="wrist_yaw" ctrlrange="-1.6057 1.6057"/>
    <position name="LARM_JOINT5" joint="LARM_JOINT5" class="wrist_pitch" ctrlrange="-1.6057 1.6057"/>
    <position name="LARM_JOINT6" joint="LARM_JOINT6" class="hand" ctrlrange="-1.0 1.0"/>
  </actuator>
</mujoco>
