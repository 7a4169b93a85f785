<?xml version="1.0"?>
<!--
  A Ridgeback-like omnidirectional base with a UR5e arm and a parallel gripper.

  The base is the root (base_footprint, on the floor); the planar motion x, y, theta is added by
  the loader (services/core/robot_model.py) as three virtual joints, as the VKC asks.
  UR5e kinematics are the published DH parameters (Universal Robots, "DH parameters for
  calculations of kinematics and dynamics"): d1 = 0.1625, a2 = -0.425, a3 = -0.3922,
  d4 = 0.1333, d5 = 0.0997, d6 = 0.0996, alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]. Each joint
  origin below is Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i), so link frames are the DH frames and
  tool0 is DH frame 6 (tests/test_robot_model.py checks this). Joint limits and velocity limits
  are those of the ur_description package for the UR5e. Geometry is primitive.
-->
<robot name="ridgeback_ur5e">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <material name="yellow"><color rgba="0.95 0.75 0.1 1"/></material>
  <material name="blue"><color rgba="0.3 0.5 0.8 1"/></material>
  <material name="dark"><color rgba="0.2 0.2 0.2 1"/></material>

  <link name="base_footprint"/>

  <link name="base_link">
    <inertial><origin xyz="0 0 0.19"/><mass value="135"/>
      <inertia ixx="8" ixy="0" ixz="0" iyy="11" iyz="0" izz="17"/></inertial>
    <visual><origin xyz="0 0 0.19"/><geometry><box size="0.96 0.79 0.28"/></geometry>
      <material name="yellow"/></visual>
    <collision><origin xyz="0 0 0.19"/><geometry><box size="0.96 0.79 0.28"/></geometry></collision>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/><origin xyz="0 0 0"/>
  </joint>

  <link name="arm_mount">
    <inertial><origin xyz="0 0 0.075"/><mass value="5"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial>
    <visual><origin xyz="0 0 0.075"/><geometry><box size="0.2 0.2 0.15"/></geometry>
      <material name="dark"/></visual>
    <collision><origin xyz="0 0 0.075"/><geometry><box size="0.2 0.2 0.15"/></geometry></collision>
  </link>
  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/><child link="arm_mount"/><origin xyz="0.25 0 0.33"/>
  </joint>

  <!-- DH base frame of the UR5e; yaw pi so that the zero posture reaches forward -->
  <link name="ur_base_link">
    <inertial><origin xyz="0 0 0"/><mass value="4"/><inertia ixx="0.0044" ixy="0" ixz="0" iyy="0.0044" iyz="0" izz="0.0072"/></inertial>
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.075" length="0.1"/></geometry>
      <material name="blue"/></visual>
  </link>
  <joint name="ur_base_joint" type="fixed">
    <parent link="arm_mount"/><child link="ur_base_link"/><origin xyz="0 0 0.15" rpy="0 0 3.141592653589793"/>
  </joint>

  <link name="shoulder_link">
    <inertial><origin xyz="0 0 0"/><mass value="3.761"/><inertia ixx="0.0103" ixy="0" ixz="0" iyy="0.0103" iyz="0" izz="0.0067"/></inertial>
    <visual><geometry><cylinder radius="0.06" length="0.15"/></geometry><material name="blue"/></visual>
    <collision><geometry><cylinder radius="0.06" length="0.15"/></geometry></collision>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="ur_base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1625" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14159265"/>
  </joint>

  <link name="upper_arm_link">
    <inertial><origin xyz="-0.2125 0 0.138"/><mass value="8.058"/>
      <inertia ixx="0.134" ixy="0" ixz="0" iyy="0.134" iyz="0" izz="0.015"/></inertial>
    <visual><origin xyz="-0.2125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.425"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="-0.2125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.425"/></geometry></collision>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14159265"/>
  </joint>

  <link name="forearm_link">
    <inertial><origin xyz="-0.1961 0 0.007"/><mass value="2.846"/>
      <inertia ixx="0.031" ixy="0" ixz="0" iyy="0.031" iyz="0" izz="0.004"/></inertial>
    <visual><origin xyz="-0.1961 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.3922"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="-0.1961 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.3922"/></geometry></collision>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150" velocity="3.14159265"/>
  </joint>

  <link name="wrist_1_link">
    <inertial><origin xyz="0 0 0"/><mass value="1.37"/><inertia ixx="0.0025" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0021"/></inertial>
    <visual><geometry><cylinder radius="0.045" length="0.12"/></geometry><material name="blue"/></visual>
    <collision><geometry><cylinder radius="0.045" length="0.12"/></geometry></collision>
  </link>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0.1333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14159265"/>
  </joint>

  <link name="wrist_2_link">
    <inertial><origin xyz="0 0 0"/><mass value="1.3"/><inertia ixx="0.0025" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0021"/></inertial>
    <visual><geometry><cylinder radius="0.045" length="0.12"/></geometry><material name="blue"/></visual>
    <collision><geometry><cylinder radius="0.045" length="0.12"/></geometry></collision>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 -0.0997 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14159265"/>
  </joint>

  <link name="wrist_3_link">
    <inertial><origin xyz="0 0 -0.02"/><mass value="0.365"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0003"/></inertial>
    <visual><origin xyz="0 0 -0.02"/><geometry><cylinder radius="0.04" length="0.04"/></geometry>
      <material name="grey"/></visual>
    <collision><origin xyz="0 0 -0.02"/><geometry><cylinder radius="0.04" length="0.04"/></geometry></collision>
  </link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0.0996 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14159265"/>
  </joint>

  <link name="tool0"/>
  <joint name="tool0_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="tool0"/><origin xyz="0 0 0"/>
  </joint>

  <!-- parallel gripper, open 0.125 m (a 0.08 m can fits with room): fingers close along tool y;
       the TCP is 0.16 m out along tool z -->
  <link name="gripper_link">
    <inertial><origin xyz="0 0 0.06"/><mass value="0.9"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 0.045"/><geometry><box size="0.06 0.12 0.09"/></geometry>
      <material name="dark"/></visual>
    <collision><origin xyz="0 0 0.045"/><geometry><box size="0.06 0.12 0.09"/></geometry></collision>
  </link>
  <joint name="gripper_joint" type="fixed">
    <parent link="tool0"/><child link="gripper_link"/><origin xyz="0 0 0"/>
  </joint>
  <link name="finger_left">
    <visual><origin xyz="0 0 0"/><geometry><box size="0.02 0.015 0.07"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.02 0.015 0.07"/></geometry></collision>
  </link>
  <joint name="finger_left_joint" type="fixed">
    <parent link="gripper_link"/><child link="finger_left"/><origin xyz="0 0.07 0.125"/>
  </joint>
  <link name="finger_right">
    <visual><origin xyz="0 0 0"/><geometry><box size="0.02 0.015 0.07"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.02 0.015 0.07"/></geometry></collision>
  </link>
  <joint name="finger_right_joint" type="fixed">
    <parent link="gripper_link"/><child link="finger_right"/><origin xyz="0 -0.07 0.125"/>
  </joint>
  <link name="gripper_tcp"/>
  <joint name="gripper_tcp_joint" type="fixed">
    <parent link="gripper_link"/><child link="gripper_tcp"/><origin xyz="0 0 0.16"/>
  </joint>
</robot>
