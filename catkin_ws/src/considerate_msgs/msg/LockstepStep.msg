# The lockstep simulator's turn, on /lockstep/step (docs/ros.md, "Lockstep"). The simulator
# has published the state of the step at simulated time `stamp` (and /clock); now `turn` runs.
# A member waits until it has received, from every publisher listed, the messages counted on
# the topics it reads, then runs, publishes and answers on /lockstep/ack.
float64 stamp
# the member (resolved node name) whose turn it is
string turn
# a join turn: take the counts as the baseline (what was sent before cannot be waited for)
# and answer at once
bool join
# counts[i] messages have been published on topics[i] by publishers[i] so far (resolved names)
string[] publishers
string[] topics
uint64[] counts
