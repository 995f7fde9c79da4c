# Periodic status of the task planner.
Header header
int32[] pending             # ids of instructions waiting in the buffer
int32[] active              # ids being navigated to or executed (at most one today)
int32[] done                # ids completed so far
float64 accumulated_reward  # sum of rewards earned by completed instructions
float64 navigation_time     # seconds spent moving
float64 processing_time     # seconds spent executing instruction functions
float64 decision_time       # seconds the planner spent deciding (wall clock)
float64 decision_latency    # seconds from the last instruction received to the move_base goal it led to
float64 time_ratio          # Eq. 5-2: processing / (processing + decision + navigation); 0 before any work
string last_error           # last error the planner met (a rejection reason, a navigation failure); empty if none
string planner              # name of the planner in use
int32[] plan                # planned order of the pending instruction ids
int32 target                # instruction being driven to or executed, or -1
int32 goal_node             # graph node of the current move_base goal, or -1
float64 trip_overhead       # seconds a trip costs beyond its edges in the travel model (start + stop)
int32[] edge_from           # the graph's edges (node ids), with ...
int32[] edge_to
float64[] edge_seconds      # ... each one's travel time in the model in force (learned or length / speed)
int32[] edge_samples        # ... and how many times it was measured
