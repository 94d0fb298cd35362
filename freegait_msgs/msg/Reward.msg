# Outcome of one executed time slice, published by the sim (or driver) after executing it.

std_msgs/Header header    # stamp: when the slice was executed
uint64 slice              # slice that produced this reward (StepCommand.slice)
float64 advance           # distance the body advanced along the heading in the slice [m] (the reward)
float64 unblocked_advance # S/n, the advance the stepping legs asked for before any cut [m]
bool blocked              # true if a supporting leg's rear border cut the advance (partly or fully)
bool held                 # true if no command was executed (rejected as unstable, or missed in
                          # realtime mode): the robot kept its configuration, advance 0
