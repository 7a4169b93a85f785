<?xml version="1.0"?>
<!--
  A closet door in its frame (Fig. 5): a wall segment 1.2 m wide with a 0.9 m door hinged about
  z at y = +0.45 that opens outward (towards +x) for q > 0. Frame: on the floor at the centre of
  the doorway, x pointing out of the closet into the room.
-->
<robot name="closet_door">
  <material name="white"><color rgba="0.9 0.9 0.88 1"/></material>
  <material name="wood"><color rgba="0.55 0.38 0.22 1"/></material>
  <material name="metal"><color rgba="0.8 0.8 0.85 1"/></material>
  <link name="closet_door">
    <inertial><mass value="50"/><inertia ixx="3" ixy="0" ixz="0" iyy="3" iyz="0" izz="3"/></inertial>
    <visual name="frame_left"><origin xyz="-0.05 0.55 1.0"/><geometry><box size="0.1 0.2 2.0"/></geometry><material name="white"/></visual>
    <collision name="frame_left"><origin xyz="-0.05 0.55 1.0"/><geometry><box size="0.1 0.2 2.0"/></geometry></collision>
    <visual name="frame_right"><origin xyz="-0.05 -0.55 1.0"/><geometry><box size="0.1 0.2 2.0"/></geometry><material name="white"/></visual>
    <collision name="frame_right"><origin xyz="-0.05 -0.55 1.0"/><geometry><box size="0.1 0.2 2.0"/></geometry></collision>
    <visual name="closet_back"><origin xyz="-0.7 0 1.0"/><geometry><box size="0.05 1.3 2.0"/></geometry><material name="white"/></visual>
    <collision name="closet_back"><origin xyz="-0.7 0 1.0"/><geometry><box size="0.05 1.3 2.0"/></geometry></collision>
  </link>
  <link name="door">
    <inertial><origin xyz="0 -0.45 1.0"/><mass value="10"/><inertia ixx="0.5" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="0.5"/></inertial>
    <visual><origin xyz="0.015 -0.45 1.0"/><geometry><box size="0.03 0.9 1.96"/></geometry><material name="wood"/></visual>
    <collision><origin xyz="0.015 -0.45 1.0"/><geometry><box size="0.03 0.9 1.96"/></geometry></collision>
  </link>
  <joint name="door_joint" type="revolute">
    <parent link="closet_door"/><child link="door"/>
    <origin xyz="0.0 0.45 0.0"/><axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.7453292519943295" effort="40" velocity="1.0"/>
  </joint>
  <link name="handle">
    <inertial><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><geometry><box size="0.02 0.02 0.16"/></geometry><material name="metal"/></visual>
    <collision><geometry><box size="0.02 0.02 0.16"/></geometry></collision>
  </link>
  <joint name="handle_joint" type="fixed">
    <parent link="door"/><child link="handle"/><origin xyz="0.085 -0.8 0.95"/>
  </joint>
</robot>
