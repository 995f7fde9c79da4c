# A person known to the robot: the fields of Table 3-1 of the thesis (Human data structure).
string name                 # name of the person
string device_address       # IP address of the person's mobile phone
bool gender                 # Table 3-1 stores a bool: true = male, false = female
int8 age                    # age in years
uint8[] shirt_color         # shirt colours as RGB triples (0-255): chest, right shoulder, left shoulder (OpenPose joints 1, 2, 5; Algorithm 3-1)
int32 LOCATION_UNKNOWN = -1
int32 location              # semantic location: topological node id, or LOCATION_UNKNOWN
int8 ACTIVITY_UNKNOWN = -1
int8 activity               # current activity class id, or ACTIVITY_UNKNOWN
string[] schedules          # the person's predefined schedules
