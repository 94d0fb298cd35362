# One executed time slice as a learner learns from it, published by the sim (or the hardware
# driver) once per slice, after its reward: the leg states the slice opened with, its reward (with
# the up set the robot executed, all false when it held) and the leg states that open the next
# one. Self-contained, so a learner needs no join; kept in a deep history (the contract's
# EXPERIENCE_QOS) so that a learner that falls behind loses no slice within that bound.

std_msgs/Header header    # stamp: when the slice was executed (the reward's stamp)
uint64 slice              # the slice: state.slice, reward.slice; next_state.slice is slice + 1
LegStates state           # the leg states that opened the slice
Reward reward             # what the robot executed in the slice and what came of it
LegStates next_state      # the leg states that open the next slice
