# One partial rule (Porta & Celaya, JAIR 23, 2005): if the view holds, executing an action that
# contains the command returns on average q. Features (bit k of the view masks):
#   bit 2*(leg-1)     : the leg is lifted
#   bit 2*(leg-1) + 1 : the leg is nearer to its rear border than its clockwise neighbour
# Elementary actions (bit leg-1 of the command masks): leg up (1) or down (0) for the slice.

uint32 id                 # identifier, unique within a rule set, stable while the rule lives
uint16 view_mask          # which of the 12 features the view tests
uint16 view_values        # required feature values (only bits set in view_mask matter)
uint8 command_mask        # which legs the command sets
uint8 command_values      # 1 = up, 0 = down (only bits set in command_mask matter)
float64 q                 # value: predicted return of actions in accordance with the rule [m]
float64 e                 # error: running mean absolute deviation of the return from q [m]
int32 confidence_index    # i, grows when a target falls inside the rule's interval
uint32 updates            # number of statistics updates received
