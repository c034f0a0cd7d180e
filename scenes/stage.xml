<!--
  odori stage: the HRP-2 upper body (models/hrp2_upper.xml) on a floor, with
  lights and the named cameras the renderer uses: front, side, three_quarter.
  The robot faces +x; all cameras aim at (0, 0, 1.0) m, the middle of the
  upper body. The legs are a static, visual-only stand (no joints, no contacts)
  so the robot does not float; the waist is welded to the world in the model.
-->
<mujoco model="hrp2_upper_stage">
  <include file="../models/hrp2_upper.xml"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="4096"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.35 0.35 0.35" specular="0.1 0.1 0.1"/>
    <map znear="0.01"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.65 0.8" rgb2="0.1 0.12 0.18" width="512" height="512"/>
    <texture name="floor_grid" type="2d" builtin="checker" rgb1="0.32 0.34 0.38" rgb2="0.26 0.28 0.31" width="512" height="512" mark="edge" markrgb="0.4 0.42 0.46"/>
    <material name="floor" texture="floor_grid" texrepeat="8 8" reflectance="0.15"/>
    <material name="stand" rgba="0.85 0.86 0.9 1" specular="0.4"/>
  </asset>

  <worldbody>
    <light name="key" pos="2.5 -2 4" dir="-0.5 0.4 -1" directional="true" diffuse="0.7 0.7 0.7" specular="0.3 0.3 0.3" castshadow="true"/>
    <light name="fill" pos="-2 2 3" dir="0.5 -0.5 -0.8" directional="true" diffuse="0.3 0.3 0.35" specular="0 0 0" castshadow="false"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="floor"/>

    <!-- visual-only legs: thighs, shins and feet of HRP-2 under the welded waist -->
    <geom name="stand_right_thigh" type="capsule" size="0.075" fromto="0 -0.08 0.69 0 -0.08 0.42" material="stand" contype="0" conaffinity="0" group="1"/>
    <geom name="stand_left_thigh" type="capsule" size="0.075" fromto="0 0.08 0.69 0 0.08 0.42" material="stand" contype="0" conaffinity="0" group="1"/>
    <geom name="stand_right_shin" type="capsule" size="0.068" fromto="0 -0.08 0.38 0 -0.08 0.12" material="stand" contype="0" conaffinity="0" group="1"/>
    <geom name="stand_left_shin" type="capsule" size="0.068" fromto="0 0.08 0.38 0 0.08 0.12" material="stand" contype="0" conaffinity="0" group="1"/>
    <geom name="stand_right_foot" type="box" size="0.12 0.07 0.03" pos="0.02 -0.08 0.03" material="blue" contype="0" conaffinity="0" group="1"/>
    <geom name="stand_left_foot" type="box" size="0.12 0.07 0.03" pos="0.02 0.08 0.03" material="blue" contype="0" conaffinity="0" group="1"/>

    <!-- named cameras, fixed in the world (xyaxes aim them at 0 0 1.0) -->
    <camera name="front" pos="2.4 0 1.2" xyaxes="0 1.0000 0 -0.0830 0 0.9965" fovy="45"/>
    <camera name="side" pos="0 -2.4 1.2" xyaxes="1.0000 0 0 0 0.0830 0.9965" fovy="45"/>
    <camera name="three_quarter" pos="1.85 -1.55 1.45" xyaxes="0.6422 0.7665 0 -0.1405 0.1177 0.9831" fovy="45"/>
  </worldbody>
</mujoco>
