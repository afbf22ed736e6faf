<!--
  carrot's Digit-class biped, written for this project from public figures of the Digit humanoid
  (total mass about 48 kg, CoM about 1.0 m above the ground when standing). docs/mujoco.md has the
  table of every mass, length and limit and where each number comes from.

  Frames: x forward, y left, z up. All joint angles zero = legs straight and vertical.
  Sign conventions: hip_pitch < 0 swings the thigh forward, knee > 0 flexes, ankle_pitch > 0 lowers the toe.
  Only the feet touch the floor (contype 2 / conaffinity 1 against the floor's 1 / 1): the legs may
  cross without colliding, as the LIP footstep planner assumes.
-->
<mujoco model="carrot_biped">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" gravity="0 0 -9.81" integrator="Euler"/>

  <default>
    <joint armature="0.05" damping="1.0" limited="true"/>
    <geom contype="0" conaffinity="0" rgba="0.55 0.6 0.7 1"/>
    <motor ctrllimited="true"/>
    <default class="foot">
      <geom type="box" contype="2" conaffinity="1" condim="3" friction="1.0 0.02 0.001" rgba="0.2 0.2 0.25 1"/>
    </default>
  </default>

  <visual>
    <global offwidth="960" offheight="720"/>
    <quality shadowsize="2048"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.84 0.86" rgb2="0.72 0.74 0.77" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="20 20" reflectance="0.05"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 6" dir="0 0 -1" directional="true" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" size="50 50 0.1" material="grid" contype="1" conaffinity="1" condim="3"/>

    <body name="torso" pos="0 0 1.1">
      <freejoint name="root"/>
      <!-- 15 kg: pelvis, battery, computer and head; its CoM sits 0.25 m above the hip axes. -->
      <inertial pos="0 0 0.25" mass="15.0" diaginertia="0.466 0.425 0.266"/>
      <geom name="pelvis" type="box" pos="0 0 0.05" size="0.1 0.15 0.06"/>
      <geom name="chest" type="box" pos="-0.02 0 0.32" size="0.12 0.17 0.2"/>
      <geom name="head" type="sphere" pos="0.02 0 0.62" size="0.09" rgba="0.3 0.35 0.45 1"/>
      <site name="torso_site" pos="0 0 0"/>

      <!-- Arms: 3.6 kg each, fixed to the torso (no joints). -->
      <body name="left_arm" pos="0 0.22 0.45">
        <inertial pos="0 0 -0.22" mass="3.6" diaginertia="0.06 0.06 0.006"/>
        <geom type="capsule" fromto="0 0 0 0.05 0.02 -0.45" size="0.04"/>
      </body>
      <body name="right_arm" pos="0 -0.22 0.45">
        <inertial pos="0 0 -0.22" mass="3.6" diaginertia="0.06 0.06 0.006"/>
        <geom type="capsule" fromto="0 0 0 0.05 -0.02 -0.45" size="0.04"/>
      </body>

      <!-- Left leg, 13.0 kg: 2.5 + 2.5 + 5.5 + 1.8 + 0.2 + 0.5, most of it at the hip as on Digit (light shin and foot). -->
      <body name="left_hip_roll_link" pos="0 0.1 0">
        <joint name="left_hip_roll" axis="1 0 0" range="-0.35 0.35"/>
        <inertial pos="0 0 -0.02" mass="2.5" diaginertia="0.005 0.005 0.005"/>
        <geom type="cylinder" fromto="-0.06 0 0 0.06 0 0" size="0.05"/>
        <body name="left_hip_yaw_link" pos="0 0 -0.05">
          <joint name="left_hip_yaw" axis="0 0 1" range="-0.6 0.6"/>
          <inertial pos="0 0 -0.02" mass="2.5" diaginertia="0.005 0.005 0.005"/>
          <body name="left_thigh" pos="0 0 -0.05">
            <joint name="left_hip_pitch" axis="0 1 0" range="-1.4 1.0"/>
            <inertial pos="0 0 -0.12" mass="5.5" diaginertia="0.08 0.08 0.01"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.5" size="0.055"/>
            <body name="left_shank" pos="0 0 -0.5">
              <joint name="left_knee" axis="0 1 0" range="0 2.3"/>
              <inertial pos="0 0 -0.15" mass="1.8" diaginertia="0.03 0.03 0.002"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.5" size="0.04"/>
              <body name="left_ankle_link" pos="0 0 -0.5">
                <joint name="left_ankle_pitch" axis="0 1 0" range="-1.0 1.0"/>
                <inertial pos="0 0 0" mass="0.2" diaginertia="0.0002 0.0002 0.0002"/>
                <body name="left_foot">
                  <joint name="left_ankle_roll" axis="1 0 0" range="-0.4 0.4"/>
                  <inertial pos="0.03 0 -0.04" mass="0.5" diaginertia="0.0006 0.0025 0.0025"/>
                  <geom name="left_sole" class="foot" pos="0.03 0 -0.04" size="0.13 0.06 0.02"/>
                  <site name="left_foot_site" pos="0.03 0 -0.06"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- Right leg: the mirror image of the left. -->
      <body name="right_hip_roll_link" pos="0 -0.1 0">
        <joint name="right_hip_roll" axis="1 0 0" range="-0.35 0.35"/>
        <inertial pos="0 0 -0.02" mass="2.5" diaginertia="0.005 0.005 0.005"/>
        <geom type="cylinder" fromto="-0.06 0 0 0.06 0 0" size="0.05"/>
        <body name="right_hip_yaw_link" pos="0 0 -0.05">
          <joint name="right_hip_yaw" axis="0 0 1" range="-0.6 0.6"/>
          <inertial pos="0 0 -0.02" mass="2.5" diaginertia="0.005 0.005 0.005"/>
          <body name="right_thigh" pos="0 0 -0.05">
            <joint name="right_hip_pitch" axis="0 1 0" range="-1.4 1.0"/>
            <inertial pos="0 0 -0.12" mass="5.5" diaginertia="0.08 0.08 0.01"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.5" size="0.055"/>
            <body name="right_shank" pos="0 0 -0.5">
              <joint name="right_knee" axis="0 1 0" range="0 2.3"/>
              <inertial pos="0 0 -0.15" mass="1.8" diaginertia="0.03 0.03 0.002"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.5" size="0.04"/>
              <body name="right_ankle_link" pos="0 0 -0.5">
                <joint name="right_ankle_pitch" axis="0 1 0" range="-1.0 1.0"/>
                <inertial pos="0 0 0" mass="0.2" diaginertia="0.0002 0.0002 0.0002"/>
                <body name="right_foot">
                  <joint name="right_ankle_roll" axis="1 0 0" range="-0.4 0.4"/>
                  <inertial pos="0.03 0 -0.04" mass="0.5" diaginertia="0.0006 0.0025 0.0025"/>
                  <geom name="right_sole" class="foot" pos="0.03 0 -0.04" size="0.13 0.06 0.02"/>
                  <site name="right_foot_site" pos="0.03 0 -0.06"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Torque limits (N m) sit above the controller's measured peaks in walking (docs/mujoco.md). -->
  <actuator>
    <motor name="left_hip_roll" joint="left_hip_roll" ctrlrange="-250 250"/>
    <motor name="left_hip_yaw" joint="left_hip_yaw" ctrlrange="-120 120"/>
    <motor name="left_hip_pitch" joint="left_hip_pitch" ctrlrange="-300 300"/>
    <motor name="left_knee" joint="left_knee" ctrlrange="-350 350"/>
    <motor name="left_ankle_pitch" joint="left_ankle_pitch" ctrlrange="-150 150"/>
    <motor name="left_ankle_roll" joint="left_ankle_roll" ctrlrange="-100 100"/>
    <motor name="right_hip_roll" joint="right_hip_roll" ctrlrange="-250 250"/>
    <motor name="right_hip_yaw" joint="right_hip_yaw" ctrlrange="-120 120"/>
    <motor name="right_hip_pitch" joint="right_hip_pitch" ctrlrange="-300 300"/>
    <motor name="right_knee" joint="right_knee" ctrlrange="-350 350"/>
    <motor name="right_ankle_pitch" joint="right_ankle_pitch" ctrlrange="-150 150"/>
    <motor name="right_ankle_roll" joint="right_ankle_roll" ctrlrange="-100 100"/>
  </actuator>
</mujoco>
