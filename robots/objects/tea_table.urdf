<?xml version="1.0"?>
<!-- A low tea table: top 0.70 x 0.50 m at 0.45 m. Frame: floor, centre of the footprint. -->
<robot name="tea_table">
  <material name="wood"><color rgba="0.45 0.3 0.2 1"/></material>
  <link name="tea_table">
    <inertial><mass value="10"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual name="top"><origin xyz="0 0 0.43"/><geometry><box size="0.7 0.5 0.04"/></geometry><material name="wood"/></visual>
    <collision name="top"><origin xyz="0 0 0.43"/><geometry><box size="0.7 0.5 0.04"/></geometry></collision>
    <visual name="leg1"><origin xyz="0.31 0.21 0.205"/><geometry><box size="0.05 0.05 0.41"/></geometry><material name="wood"/></visual>
    <collision name="leg1"><origin xyz="0.31 0.21 0.205"/><geometry><box size="0.05 0.05 0.41"/></geometry></collision>
    <visual name="leg2"><origin xyz="-0.31 0.21 0.205"/><geometry><box size="0.05 0.05 0.41"/></geometry><material name="wood"/></visual>
    <collision name="leg2"><origin xyz="-0.31 0.21 0.205"/><geometry><box size="0.05 0.05 0.41"/></geometry></collision>
    <visual name="leg3"><origin xyz="0.31 -0.21 0.205"/><geometry><box size="0.05 0.05 0.41"/></geometry><material name="wood"/></visual>
    <collision name="leg3"><origin xyz="0.31 -0.21 0.205"/><geometry><box size="0.05 0.05 0.41"/></geometry></collision>
    <visual name="leg4"><origin xyz="-0.31 -0.21 0.205"/><geometry><box size="0.05 0.05 0.41"/></geometry><material name="wood"/></visual>
    <collision name="leg4"><origin xyz="-0.31 -0.21 0.205"/><geometry><box size="0.05 0.05 0.41"/></geometry></collision>
  </link>
</robot>
