# pepper_sim's state of the run, on ~status once per simulated second.
Header header
# simulated seconds per wall second over the last status period
float64 real_time_factor
# the clock steps only when the lockstep members have answered
bool lockstep
# members that take part in every step, and those not (or no longer) answering
string[] members
string[] missing
uint64 steps
# lockstep turns that ran out of time (~lockstep_timeout) and went on without an answer
uint64 late_answers
# free-running: steps at which the controller's command was overdue (the governor slowed down)
uint64 late_commands
uint32 collisions
# the footprint's distance to the nearest obstacle now and its smallest value over the run, m
float64 clearance
float64 min_clearance
# a hash of every ground-truth pose the robot moved to: equal digests, equal trajectories
string trajectory_digest
float64 distance_travelled
