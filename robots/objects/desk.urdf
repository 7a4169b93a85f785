<?xml version="1.0"?>
<!-- A desk: top 1.20 x 0.60 m at 0.74 m. Frame: floor, centre of the footprint. -->
<robot name="desk">
  <material name="white"><color rgba="0.85 0.85 0.8 1"/></material>
  <link name="desk">
    <inertial><mass value="25"/><inertia ixx="2" ixy="0" ixz="0" iyy="2" iyz="0" izz="2"/></inertial>
    <visual name="top"><origin xyz="0 0 0.715"/><geometry><box size="1.2 0.6 0.05"/></geometry><material name="white"/></visual>
    <collision name="top"><origin xyz="0 0 0.715"/><geometry><box size="1.2 0.6 0.05"/></geometry></collision>
    <visual name="leg_left"><origin xyz="0 0.28 0.345"/><geometry><box size="0.55 0.04 0.69"/></geometry><material name="white"/></visual>
    <collision name="leg_left"><origin xyz="0 0.28 0.345"/><geometry><box size="0.55 0.04 0.69"/></geometry></collision>
    <visual name="leg_right"><origin xyz="0 -0.28 0.345"/><geometry><box size="0.55 0.04 0.69"/></geometry><material name="white"/></visual>
    <collision name="leg_right"><origin xyz="0 -0.28 0.345"/><geometry><box size="0.55 0.04 0.69"/></geometry></collision>
  </link>
</robot>
