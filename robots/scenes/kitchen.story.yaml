# The kitchen's story: the tea box from the desk into the drawer, the drawer closed again, and
# the coffee can from the open shelf to the tea table. While the robot puts the box in the
# drawer a person takes the coffee can off the shelf (or the tea table, if it is there by
# then) and puts it on the counter, so the robot picks it from there; while the robot goes to
# fetch the box a person walks from the north-east corner down the room and back. (A person
# left standing about 1 m from where the robot must stand holds the MPC 5-10 cm off its goal:
# README, "Known limitations".)
goal: ["(inside tea_box drawer_unit)", "(closed drawer_unit)", "(on coffee_can tea_table)"]
interventions:
  - during: {action: "place tea_box drawer_unit", occurrence: 1}
    do: {kind: move_object, object: coffee_can, position: [2.3, -2.05, 0.8]}
  - during: {action: "pick tea_box", occurrence: 1, delay: 1.0}
    do: {kind: add_pedestrian, id: walker, position: [3.1, 2.1], waypoints: [[1.6, -1.0], [3.1, 2.1]], speed: 0.5}
