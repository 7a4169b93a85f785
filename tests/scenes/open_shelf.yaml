# An open shelf (no door) against the north wall, its opening on its own -y side, facing the
# room; a can on the desk. Tests: a container without a door is always open, and is picked
# from and placed into through the side its opening faces.
name: open_shelf
robot:
  urdf: ridgeback_ur5e.urdf
  spheres: ridgeback_ur5e_spheres.yaml
  base: [1.0, 0.0, 0.0]
  arm: [0.0, -2.0, 2.2, -1.77, -1.5708, 0.0]
bounds: {min: [-1.5, -3.0], max: [5.0, 3.0]}
objects:
  - name: shelf
    urdf: objects/open_shelf.urdf
    pose: {xyz: [3.0, 2.73, 0.0], rpy: [0.0, 0.0, 0.0]}
    container:
      min: [-0.38, -0.225, 0.05]
      max: [0.38, 0.205, 0.86]
      surfaces: [{height: 0.45, min: [-0.37, -0.2], max: [0.37, 0.2]}]
      opening: -y
  - name: desk
    urdf: objects/desk.urdf
    pose: {xyz: [1.8, -2.35, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: {height: 0.74, min: [-0.6, -0.3], max: [0.6, 0.3]}
  - name: tea_can
    urdf: objects/tea_can.urdf
    pose: {xyz: [1.8, -2.2, 0.80], rpy: [0.0, 0.0, 0.0]}
    movable: {half_height: 0.06, radius: 0.04}
walls:
  - {name: wall_north, center: [1.75, 3.05], length: 6.6, yaw: 0.0}
  - {name: wall_south, center: [1.75, -3.05], length: 6.6, yaw: 0.0}
  - {name: wall_west, center: [-1.55, 0.0], length: 6.2, yaw: 1.5707963267948966}
  - {name: wall_east, center: [5.05, 0.0], length: 6.2, yaw: 1.5707963267948966}
