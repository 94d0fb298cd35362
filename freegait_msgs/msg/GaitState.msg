# Gait state computed by the gait node from LegStates, for diagnostics and plots.

std_msgs/Header header    # stamp: of the LegStates it was computed from
uint64 slice              # slice of the LegStates it was computed from
string relations          # the six relations in circuit order from leg 1, e.g. "<><><>"; symbol k
                          # relates circuit legs k and k+1: '<' means the second is nearer its rear
                          # border (smaller rear margin) and should step first
string state              # the same with the legs, e.g. "1<2>4<6>5<3>1"
uint8 ccn                 # clockwise circularity number: count of '<' in relations, 0..6
bool[6] allowed           # legs allowed to step by the rule applied, indexed as in LegStates
string virtual_relations  # relations the strategy acted on when they differ from the real ones
                          # (CCN recovery); empty otherwise
uint8 virtual_ccn         # CCN of virtual_relations; equals ccn when virtual_relations is empty
string strategy           # name of the strategy in use
