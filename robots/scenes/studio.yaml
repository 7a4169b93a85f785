# A studio flat: an L-shaped room (a main room and a wing to its north-west), a partition
# wall half across the main room, the cabinet against the south wall facing north, the tea
# table in the wing (round the corner of the L), the desk along the west wall.
# Format: README.md, "Scene files". Poses: xyz (m), rpy (rad).
name: studio
robot:
  urdf: ridgeback_ur5e.urdf
  spheres: ridgeback_ur5e_spheres.yaml
  base: [0.6, -0.2, 0.0]
  arm: [0.0, -2.0, 2.2, -1.77, -1.5708, 0.0]
bounds: {min: [-2.5, -2.5], max: [3.5, 4.0]}
objects:
  - name: cabinet
    urdf: objects/cabinet.urdf
    pose: {xyz: [2.3, -2.1, 0.0], rpy: [0.0, 0.0, 1.5707963267948966]}
    joints: {door_joint: 0.0}
    articulated:
      joint: door_joint
      handle: handle
      open: 1.5708
      closed: 0.0
      open_above: 1.2
      closed_below: 0.08
    container:
      min: [-0.205, -0.38, 0.05]
      max: [0.225, 0.38, 0.86]
      surfaces: [{height: 0.45, min: [-0.2, -0.37], max: [0.2, 0.37]}]
  - name: tea_table
    urdf: objects/tea_table.urdf
    pose: {xyz: [-1.0, 3.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: {height: 0.45, min: [-0.35, -0.25], max: [0.35, 0.25]}
  - name: desk
    urdf: objects/desk.urdf
    pose: {xyz: [-2.1, 0.0, 0.0], rpy: [0.0, 0.0, 1.5707963267948966]}
    support: {height: 0.74, min: [-0.6, -0.3], max: [0.6, 0.3]}
  - name: tea_can
    urdf: objects/tea_can.urdf
    pose: {xyz: [2.3, -2.07, 0.51], rpy: [0.0, 0.0, 0.0]}
    movable: {half_height: 0.06, radius: 0.04}
walls:  # segments: centre (m), length (m), yaw (rad); 0.1 m thick about the centre line
  - {name: wall_south, center: [0.5, -2.55], length: 6.2, yaw: 0.0}
  - {name: wall_east, center: [3.55, -0.75], length: 3.7, yaw: 1.5707963267948966}
  - {name: wall_main_north, center: [2.05, 1.05], length: 3.1, yaw: 0.0}
  - {name: wall_wing_east, center: [0.55, 2.55], length: 3.1, yaw: 1.5707963267948966}
  - {name: wall_wing_north, center: [-1.0, 4.05], length: 3.2, yaw: 0.0}
  - {name: wall_west, center: [-2.55, 0.75], length: 6.7, yaw: 1.5707963267948966}
  - {name: partition, center: [-0.6, -1.8], length: 1.4, yaw: 1.5707963267948966}
