# What visual perception knows about one person in one frame (thesis Section 3.2).
BoundingBox box
string name                 # identity from shirt colours (Algorithm 3-1); empty = not recognised
float32 identity_distance   # colour metric to that person (Eq. 3-10, mean of 3 joints); -1 if none
uint8[] shirt_color         # RGB triples at chest, right and left shoulder; empty if not seen
bool localized              # true when position/room below are valid
geometry_msgs/Point position  # map frame, metres (depth + pinhole model, Eq. 3-3..3-5)
string room                 # semantic room from the map's room areas; empty if unknown
int32 location              # graph node id of that room nearest the person; -1 if unknown
string activity             # detailed activity, or the posture (sitting/standing/lying), or "others"
bool detailed               # true when activity is a detailed one above the threshold
string[] activity_labels    # eat, drink, watch_tv, chat, call, read, work, store, sleep, go_out, wash, others
float32[] activity_probabilities  # P(a) of Eq. 3-11 for each label
string[] near_hands         # classes of the objects near the hands (Algorithm 3-2)
string[] in_sight           # classes of the objects in the eyesight
bool looking_at_hands
