<?xml version="1.0"?>
<!--
  An open shelf unit, no door: 0.80 m wide (x), 0.45 m deep (y), 0.90 m tall, one shelf.
  Frame: on the floor at the centre of the footprint; the open side faces -y (a scene says
  so with `container: {opening: -y}`), the back is at +y.
-->
<robot name="open_shelf">
  <material name="wood"><color rgba="0.55 0.42 0.3 1"/></material>
  <link name="open_shelf">
    <inertial><mass value="20"/><inertia ixx="2" ixy="0" ixz="0" iyy="2" iyz="0" izz="2"/></inertial>
    <visual name="bottom"><origin xyz="0 0 0.025"/><geometry><box size="0.8 0.45 0.05"/></geometry><material name="wood"/></visual>
    <collision name="bottom"><origin xyz="0 0 0.025"/><geometry><box size="0.8 0.45 0.05"/></geometry></collision>
    <visual name="top"><origin xyz="0 0 0.88"/><geometry><box size="0.8 0.45 0.04"/></geometry><material name="wood"/></visual>
    <collision name="top"><origin xyz="0 0 0.88"/><geometry><box size="0.8 0.45 0.04"/></geometry></collision>
    <visual name="left"><origin xyz="-0.39 0 0.45"/><geometry><box size="0.02 0.45 0.82"/></geometry><material name="wood"/></visual>
    <collision name="left"><origin xyz="-0.39 0 0.45"/><geometry><box size="0.02 0.45 0.82"/></geometry></collision>
    <visual name="right"><origin xyz="0.39 0 0.45"/><geometry><box size="0.02 0.45 0.82"/></geometry><material name="wood"/></visual>
    <collision name="right"><origin xyz="0.39 0 0.45"/><geometry><box size="0.02 0.45 0.82"/></geometry></collision>
    <visual name="back"><origin xyz="0 0.215 0.45"/><geometry><box size="0.76 0.02 0.82"/></geometry><material name="wood"/></visual>
    <collision name="back"><origin xyz="0 0.215 0.45"/><geometry><box size="0.76 0.02 0.82"/></geometry></collision>
    <visual name="shelf"><origin xyz="0 0 0.44"/><geometry><box size="0.76 0.41 0.02"/></geometry><material name="wood"/></visual>
    <collision name="shelf"><origin xyz="0 0 0.44"/><geometry><box size="0.76 0.41 0.02"/></geometry></collision>
  </link>
</robot>
