# The simulated household's people, for the camera simulator (sim_cameras, sim.launch
# vision:=true; vision_shirts): where each person stands (map frame of household.yaml,
# metres: the body centre on the floor, at least 0.45 m clear of walls and 0.6 m from the
# graph's nodes; for the cameras only, pepper_sim's laser does not see them) and their shirt
# colour [R, G, B]. Everybody is the person of Debian's darknet photo
# (person.jpg) with her anorak re-tinted to that colour, its shading kept
# (considerate_vision::sim_camera::Sprite::retint). The colours the perception pipeline
# measures on them are the shirt_color of household_people.yaml (regenerate with
# `cargo run -p considerate_vision --bin vision_shirts`); their names are the same people.
people:
  - {name: Alex, x: 1.40, y: 10.20, shirt: [200, 35, 35]}     # office, red
  - {name: Bob, x: 1.20, y: 6.10, shirt: [40, 160, 60]}       # living room, north-west corner, green
  - {name: Carol, x: 4.45, y: 3.20, shirt: [225, 200, 40]}    # dining room, by the table, yellow
  - {name: Dana, x: 4.00, y: 10.90, shirt: [140, 50, 180]}    # bedroom, purple
  - {name: Eli, x: 5.60, y: 1.40, shirt: [225, 225, 220]}     # kitchen, white
