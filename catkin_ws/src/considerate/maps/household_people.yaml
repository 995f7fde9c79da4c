# The simulated household's Human database (Table 3-1), on the node ids of
# household_graph.yaml: 0 office, 1 bedroom, 4 living_room, 5 dining_room, 7 kitchen,
# 8 caregiver_place. verbal_perception starts from this file (~initial_people) when its
# own database (~people, default $ROS_HOME/considerate/people.yaml) does not exist yet, and
# never writes this one. device_address: each person's phone (the thesis uses its IP
# address). location: where the person was last seen; room: where to look otherwise.
# shirt_color: RGB at the chest, right shoulder and left shoulder (Algorithm 3-1), as visual
# perception measures them on the simulated household's people (household_people_sim.yaml,
# seen from 2 m; `cargo run -p considerate_vision --bin vision_shirts` prints them), so the
# camera simulator's people are recognised at the default threshold 200.
people:
  - name: Alex
    device_address: 10.0.0.11
    gender: male
    age: 34
    shirt_color: [198, 34, 34, 254, 50, 49, 229, 40, 40]
    location: 0
    room: 0
    activity: working
    schedules: ["09:00 work in the office"]
  - name: Bob
    device_address: 10.0.0.12
    gender: male
    age: 81
    shirt_color: [40, 161, 60, 54, 217, 81, 47, 189, 71]
    location: 4
    room: 1
    schedules: ["08:00 breakfast", "14:00 nap"]
  - name: Carol
    device_address: 10.0.0.13
    gender: female
    age: 45
    shirt_color: [234, 209, 41, 254, 253, 57, 253, 240, 49]
    location: 8
    room: 8
    activity: caregiving
    schedules: ["12:30 lunch in the dining room"]
  - name: Dana
    device_address: 10.0.0.14
    gender: female
    age: 19
    shirt_color: [140, 49, 181, 184, 65, 236, 164, 58, 211]
    location: 1
    room: 1
    activity: reading
  - name: Eli
    device_address: 10.0.0.15
    gender: male
    age: 12
    shirt_color: [233, 233, 229, 252, 252, 252, 253, 253, 252]
    room: 7
    schedules: ["16:00 homework"]
