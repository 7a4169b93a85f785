"""The shared robotics core: the robot model, scenes, rigid transforms, IK and collision
geometry that every service stands on."""
