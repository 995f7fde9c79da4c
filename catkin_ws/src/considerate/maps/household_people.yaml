# The simulated household's Human database (Table 3-1), on the node ids of
# household_graph.yaml: 0 office, 1 bedroom, 4 living_room, 5 dining_room, 7 kitchen,
# 8 caregiver_place. verbal_perception starts from this file (~initial_people) when its
# own database (~people, default $ROS_HOME/considerate/people.yaml) does not exist yet, and
# never writes this one. device_address: each person's phone (the thesis uses its IP
# address). location: where the person was last seen; room: where to look otherwise.
people:
  - name: Alex
    device_address: 10.0.0.11
    gender: male
    age: 34
    location: 0
    room: 0
    activity: working
    schedules: ["09:00 work in the office"]
  - name: Bob
    device_address: 10.0.0.12
    gender: male
    age: 81
    location: 4
    room: 1
    schedules: ["08:00 breakfast", "14:00 nap"]
  - name: Carol
    device_address: 10.0.0.13
    gender: female
    age: 45
    location: 8
    room: 8
    activity: caregiving
    schedules: ["12:30 lunch in the dining room"]
  - name: Dana
    device_address: 10.0.0.14
    gender: female
    age: 19
    location: 1
    room: 1
    activity: reading
  - name: Eli
    device_address: 10.0.0.15
    gender: male
    age: 12
    room: 7
    schedules: ["16:00 homework"]
