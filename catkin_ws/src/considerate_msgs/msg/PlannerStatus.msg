# Periodic status of the task planner.
Header header
int32[] pending             # ids of instructions waiting in the buffer
int32[] active              # ids being navigated to or executed (at most one today)
int32[] done                # ids completed so far
float64 accumulated_reward  # sum of rewards earned by completed instructions
float64 navigation_time     # seconds spent moving
float64 processing_time     # seconds spent executing instruction functions
float64 time_ratio          # navigation_time / (navigation_time + processing_time); 0 if both 0
string last_error           # last error the planner met; empty if none
