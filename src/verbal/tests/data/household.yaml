# Test household on the node ids of scenarios/household_day.yaml:
# 0 office, 1 bedroom, 4 living_room, 5 dining_room, 7 kitchen, 8 caregiver_place.
people:
  - name: Alex
    device_address: 10.0.0.11
    gender: male
    age: 34
    shirt_color: [3]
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
  - name: Dana
    device_address: 10.0.0.14
    gender: female
    age: 19
    room: 1
    activity: reading
  - name: Eli
    device_address: 10.0.0.15
