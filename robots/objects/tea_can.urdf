<?xml version="1.0"?>
<!-- A tea can: cylinder r = 0.04 m, h = 0.12 m. Frame: at the centre of the can. -->
<robot name="tea_can">
  <material name="green"><color rgba="0.2 0.55 0.3 1"/></material>
  <link name="tea_can">
    <inertial><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0003"/></inertial>
    <visual><geometry><cylinder radius="0.04" length="0.12"/></geometry><material name="green"/></visual>
    <collision><geometry><cylinder radius="0.04" length="0.12"/></geometry></collision>
  </link>
</robot>
