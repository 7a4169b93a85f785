# Collision spheres of ridgeback_ur5e.urdf (Sec. IV-A of the paper: 0.4 m for the base,
# 0.15 m for the arm; both are radii). Centres are in the named link's frame (m).
# Used by the MPC (pedestrians, walls, furniture planes) and by the simulator's pedestrian
# contacts; tests/test_robot_model.py checks that they cover every link's collision geometry.
base_radius: 0.4
arm_radius: 0.15
spheres:
  - {link: base_link, center: [0.24, 0.2, 0.2], radius: 0.4}
  - {link: base_link, center: [0.24, -0.2, 0.2], radius: 0.4}
  - {link: base_link, center: [-0.24, 0.2, 0.2], radius: 0.4}
  - {link: base_link, center: [-0.24, -0.2, 0.2], radius: 0.4}
  - {link: shoulder_link, center: [0.0, 0.0, 0.0], radius: 0.15}
  - {link: upper_arm_link, center: [-0.14, 0.0, 0.0], radius: 0.15}
  - {link: upper_arm_link, center: [-0.28, 0.0, 0.0], radius: 0.15}
  - {link: upper_arm_link, center: [-0.425, 0.0, 0.0], radius: 0.15}
  - {link: forearm_link, center: [-0.13, 0.0, 0.0], radius: 0.15}
  - {link: forearm_link, center: [-0.26, 0.0, 0.0], radius: 0.15}
  - {link: forearm_link, center: [-0.39, 0.0, 0.05], radius: 0.15}
  - {link: wrist_2_link, center: [0.0, 0.0, -0.015], radius: 0.15}
  - {link: gripper_link, center: [0.0, 0.0, 0.08], radius: 0.15}
