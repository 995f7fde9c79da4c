# What the household's people call its places, beyond the graph's node names
# (maps/household_graph.yaml) and the generic room names of the verbal dictionary
# (lounge, sofa, study, front door, ...). verbal_perception reads it beside the graph
# (~places; default: the graph's file with _graph replaced by _places). Keys are graph
# node names; a name listed here means that node only.
places:
  office: [alex's desk, alex's office]
  caregiver_place: [carol's desk, carol's place, carol's corner, nurse's corner, nurse corner, nurse's station]
  alley: [hallway upstairs, upstairs hallway, upstairs corridor]
  welcome_place: [hall by the door]
