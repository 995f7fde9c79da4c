# A lockstep member's answer to its turn, on /lockstep/ack (docs/ros.md, "Lockstep").
# the step answered (the turn's stamp); < 0: a hello, asking to join
float64 stamp
# the member (resolved node name)
string node
# when it must run next, simulated s: 0 = at the next step, < 0 = only when a trigger topic
# has news, else the first step at or after this time
float64 next
# topics (resolved) whose messages from the simulator need this member's turn
string[] triggers
# what this member has published so far, per topic (resolved)
string[] topics
uint64[] counts
