# Up/down decision for every leg for one time slice, published by the gait node.
# A leg commanded up while on the ground starts a step (it is transferred forward within the slice);
# a leg commanded down while in the air descends and lands at the start of the slice.
# Legs are indexed as in LegStates (index = leg number - 1). The sim/driver executes a command only
# if no two neighbouring legs would be in the air (stability rule) and only for its current slice.

std_msgs/Header header    # stamp: when the command was decided
uint64 slice              # slice this command is for: LegStates.slice of the state it answers
bool[6] up                # true: the leg is in the air during the slice; false: on the ground
string strategy           # name of the strategy that decided it (basic, ccn, tripod, learned, ...)
