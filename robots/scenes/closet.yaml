# The MPC simulations of Fig. 5: a closet door in a room. The robot approaches and grasps the
# handle (pick) and opens the door (place) while pedestrians walk by. Format: see README.md.
# The robot starts west of the closet and drives east along the room, so that the pedestrian
# of Fig. 5a, from (-0.8, 4.2) m at (0.1, 0.35) m/s, crosses its path (README, "Fig. 5").
name: closet
robot:
  urdf: ridgeback_ur5e.urdf
  spheres: ridgeback_ur5e_spheres.yaml
  base: [-1.5, 5.7, 0.0]
  arm: [0.0, -2.0, 2.2, -1.77, -1.5708, 0.0]
bounds: {min: [-3.0, 2.0], max: [3.0, 7.6]}
objects:
  - name: closet
    urdf: objects/closet_door.urdf
    pose: {xyz: [1.6, 6.8, 0.0], rpy: [0.0, 0.0, -1.5707963267948966]}
    joints: {door_joint: 0.0}
    articulated:
      joint: door_joint
      handle: handle
      open: 1.5708
      closed: 0.0
      open_above: 1.2
      closed_below: 0.08
walls:
  - {name: wall_north, center: [0.0, 7.65], length: 6.2, yaw: 0.0}
  - {name: wall_south, center: [0.0, 1.95], length: 6.2, yaw: 0.0}
  - {name: wall_west, center: [-3.05, 4.8], length: 5.8, yaw: 1.5707963267948966}
  - {name: wall_east, center: [3.05, 4.8], length: 5.8, yaw: 1.5707963267948966}
