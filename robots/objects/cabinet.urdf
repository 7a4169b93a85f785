<?xml version="1.0"?>
<!--
  A cabinet 0.45 m deep (x), 0.80 m wide (y), 0.90 m tall, with one shelf and one door.
  Frame: on the floor at the centre of the footprint, x out of the front (the door side).
  The door hinges about z at the front left edge (y = +0.40) and opens outward for q > 0
  (0 closed, pi/2 open). The handle is a vertical bar near the door's free edge.
-->
<robot name="cabinet">
  <material name="wood"><color rgba="0.6 0.4 0.25 1"/></material>
  <material name="metal"><color rgba="0.8 0.8 0.85 1"/></material>
  <link name="cabinet">
    <inertial><mass value="30"/><inertia ixx="2" ixy="0" ixz="0" iyy="2" iyz="0" izz="2"/></inertial>
    <visual name="bottom"><origin xyz="0 0 0.025"/><geometry><box size="0.45 0.8 0.05"/></geometry><material name="wood"/></visual>
    <collision name="bottom"><origin xyz="0 0 0.025"/><geometry><box size="0.45 0.8 0.05"/></geometry></collision>
    <visual name="top"><origin xyz="0 0 0.88"/><geometry><box size="0.45 0.8 0.04"/></geometry><material name="wood"/></visual>
    <collision name="top"><origin xyz="0 0 0.88"/><geometry><box size="0.45 0.8 0.04"/></geometry></collision>
    <visual name="left"><origin xyz="0 0.39 0.45"/><geometry><box size="0.45 0.02 0.82"/></geometry><material name="wood"/></visual>
    <collision name="left"><origin xyz="0 0.39 0.45"/><geometry><box size="0.45 0.02 0.82"/></geometry></collision>
    <visual name="right"><origin xyz="0 -0.39 0.45"/><geometry><box size="0.45 0.02 0.82"/></geometry><material name="wood"/></visual>
    <collision name="right"><origin xyz="0 -0.39 0.45"/><geometry><box size="0.45 0.02 0.82"/></geometry></collision>
    <visual name="back"><origin xyz="-0.215 0 0.45"/><geometry><box size="0.02 0.76 0.82"/></geometry><material name="wood"/></visual>
    <collision name="back"><origin xyz="-0.215 0 0.45"/><geometry><box size="0.02 0.76 0.82"/></geometry></collision>
    <visual name="shelf"><origin xyz="0 0 0.44"/><geometry><box size="0.41 0.76 0.02"/></geometry><material name="wood"/></visual>
    <collision name="shelf"><origin xyz="0 0 0.44"/><geometry><box size="0.41 0.76 0.02"/></geometry></collision>
  </link>
  <link name="door">
    <inertial><origin xyz="0 -0.4 0.45"/><mass value="4"/><inertia ixx="0.2" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.2"/></inertial>
    <visual><origin xyz="0.01 -0.4 0.45"/><geometry><box size="0.02 0.8 0.86"/></geometry><material name="wood"/></visual>
    <collision><origin xyz="0.01 -0.4 0.45"/><geometry><box size="0.02 0.8 0.86"/></geometry></collision>
  </link>
  <joint name="door_joint" type="revolute">
    <parent link="cabinet"/><child link="door"/>
    <origin xyz="0.225 0.4 0.0"/><axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.7453292519943295" effort="20" velocity="1.0"/>
  </joint>
  <link name="handle">
    <inertial><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><geometry><box size="0.02 0.02 0.16"/></geometry><material name="metal"/></visual>
    <collision><geometry><box size="0.02 0.02 0.16"/></geometry></collision>
  </link>
  <joint name="handle_joint" type="fixed">
    <parent link="door"/><child link="handle"/><origin xyz="0.075 -0.72 0.62"/>
  </joint>
</robot>
