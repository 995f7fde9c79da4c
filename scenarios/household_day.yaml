# A simulated day in the thesis household (Section 5.1): requests arrive
# over time, as people would make them, on the household graph of
# maps/household_graph.yaml (kept identical by a test). Priorities follow
# Table 5-5. `speech:` (beyond the planner contract) scripts what people say to
# the robot through their phones; the ROS demo plays it into verbal_perception
# (the planner command ignores it). Run it with:
#   cargo run --release --quiet --bin considerate -- plan --scenario scenarios/household_day.yaml
graph:
  nodes:
    - {id: 0, name: office, x: 1.90, y: 9.60}
    - {id: 1, name: bedroom, x: 4.40, y: 9.90}
    - {id: 2, name: charging_place, x: 5.90, y: 7.35}
    - {id: 3, name: alley, x: 3.00, y: 7.35}
    - {id: 4, name: living_room, x: 2.60, y: 4.60}
    - {id: 5, name: dining_room, x: 5.25, y: 3.30}
    - {id: 6, name: welcome_place, x: 1.30, y: 1.10}
    - {id: 7, name: kitchen, x: 5.00, y: 1.60}
    - {id: 8, name: caregiver_place, x: 2.80, y: 3.30}
  edges:
    - {from: 0, to: 1, length: 6.25}
    - {from: 0, to: 3, length: 2.61}
    - {from: 1, to: 2, length: 3.25}
    - {from: 1, to: 3, length: 3.81}
    - {from: 2, to: 3, length: 2.90}
    - {from: 3, to: 4, length: 3.50}
    - {from: 4, to: 5, length: 3.13}
    - {from: 4, to: 6, length: 3.73}
    - {from: 4, to: 8, length: 1.32}
    - {from: 5, to: 7, length: 1.72}
    - {from: 6, to: 8, length: 2.78}
    - {from: 7, to: 8, length: 4.70}
robot:
  start_node: 2          # the charging place
  speed: 0.35            # Pepper's top base speed, m/s
instructions:
  - {id: 1, priority: negative, type: human, start_time: 0, duration: 60, source: alex, target: alex, status: negative, function: chat, destination: 0}
  - {id: 2, priority: self_generated, type: robot, start_time: 5, duration: 20, source: robot, target: dana, status: reading, function: play_music, destination: 1}
  - {id: 3, priority: physical, type: human, start_time: 30, duration: 30, source: bob, target: bob, status: physical, function: bring_medicine, destination: 4}
  - {id: 4, priority: neutral, type: human, start_time: 40, duration: 20, source: caregiver, target: bob, status: neutral, function: check_status, destination: 4}
  - {id: 5, previous_id: 4, priority: neutral, type: human, start_time: 40, duration: 15, source: caregiver, target: caregiver, status: neutral, function: report, destination: 8}
  - {id: 6, priority: positive, type: human, start_time: 90, duration: 45, source: carol, target: carol, status: positive, function: chat, destination: 5}
  - {id: 7, priority: neutral, type: human, start_time: 120, duration: 10, source: guest, target: guest, status: neutral, function: welcome, destination: 6}
  - {id: 8, priority: self_generated, type: robot, start_time: 150, duration: 10, source: robot, target: eli, status: off_schedule, function: remind, destination: 7}
  - {id: 9, priority: physical, type: human, start_time: 200, duration: 40, source: alex, target: alex, status: physical, function: call_caregiver, destination: 0}
  - {id: 10, priority: negative, type: human, start_time: 210, duration: 30, source: dana, target: dana, status: negative, function: encourage, destination: 1}
  - {id: 11, priority: neutral, type: human, start_time: 260, duration: 20, source: bob, target: bob, status: neutral, function: chat, destination: 8}
  - {id: 12, priority: positive, type: human, start_time: 300, duration: 20, source: carol, target: carol, status: positive, function: play_music, destination: 5}
speech:                  # seconds from the start, the phone's device address, the sentence
  - {time: 20, device: 10.0.0.14, text: "I feel lonely, can you talk with me?"}
  - {time: 100, device: 10.0.0.13, text: "Please check Eli's status."}
  - {time: 240, device: 10.0.0.12, text: "I have a headache, please bring my medicine."}
