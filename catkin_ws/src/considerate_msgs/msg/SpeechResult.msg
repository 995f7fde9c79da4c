# What verbal_perception made of one spoken input (SpokenText on /speech, or std_msgs/String
# on a per-device topic). Published on /considerate/verbal/result for every input, accepted
# or rejected, so a phone app can show the answer.
Header header               # stamp: when the robot received the input
string device_address       # the sender's device address (for a per-device topic: the configured one)
string topic                # the topic the input came in on
string speaker              # the sender's name from the Human database; empty when not identified
bool accepted               # false: rejected, nothing is executed; reason says why
string reason               # why it was rejected; empty when accepted
string reply                # what the robot says back (also published on /considerate/say)
bool asking                 # the reply asks a clarifying question ("Where should I go?"); the
                            # speaker's next sentence may answer it ("the kitchen")
string mood                 # "positive", "neutral" or "negative" (VADER, thresholds +-0.05); empty when rejected
float64 compound            # VADER compound score in [-1, 1]; 0 when rejected
string[] functions          # functions asked for, in order (e.g. "chat", "check_status", "tell_time")
string[] answered           # of those, the questions answered at once in the reply (e.g. "tell_time")
string[] conditions         # physical conditions stated (e.g. "headache")
int32[] instruction_ids     # ids of the instructions published on /instructions, in order
