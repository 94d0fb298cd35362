# Rule-set update published by the learner on freegait/rules: either a full snapshot (latched,
# for late joiners) or an increment since the previous message.

std_msgs/Header header    # stamp: when it was published (learner clock); it orders both topics
uint64 slice              # the rules to act on slice `slice` (learned from the slices before it)
bool snapshot             # true: rules is the whole set (removed_ids empty); false: an increment
# The rules created or updated (the full set when snapshot), one per index k of the arrays below
# (all of one length). Rule k (Porta & Celaya, JAIR 23, 2005): if the view holds, executing an
# action that contains the command returns on average q[k]. Features (bit b of the view masks):
#   bit 2*(leg-1)     : the leg is lifted
#   bit 2*(leg-1) + 1 : the leg is nearer to its rear border than its clockwise neighbour
#   features "margins" only: bit 12 + 2*(leg-1) + j: the leg's rear margin is below 10 mm (j = 0)
#   or 25 mm (j = 1)
# Elementary actions (bit leg-1 of the command masks): leg up (1) or down (0) for the slice.
# Arrays rather than one message per rule: a sequence of numbers is copied in one go, a message per
# rule is built and read field by field in Python (most of the learning graph's time; README).
uint32[] ids              # identifier, stable while the rule lives; strictly ascending (the
                          # learner's order of its rules: evaluation breaks ties by it)
string features           # the feature set the views test: paper (12 bits) or margins (24)
uint32[] view_mask        # which features the view tests
uint32[] view_values      # required feature values (only bits set in view_mask matter)
uint8[] command_mask      # which legs the command sets
uint8[] command_values    # 1 = up, 0 = down (only bits set in command_mask matter)
float64[] q               # value: predicted return of actions in accordance with the rule [m]
float64[] e               # error: running mean absolute deviation of the return from q [m]
int32[] confidence_index  # i, grows when a target falls inside the rule's interval
uint32[] updates          # number of statistics updates received
uint32[] removed_ids      # ids of rules eliminated since the previous message
float64 empty_rule_error  # e of the empty rule (the global error used to blend the others) [m]
float64 beta              # maximum confidence of the confidence function c = f(i) [1]
float64 eta               # confidence index at which c reaches beta [1]
# How actions are evaluated with these rules (the learner's parameters of the same names):
bool descend              # every lifted leg descends: actions keep no lifted leg up
bool fading               # exploration intervals q +- 2 eps / sqrt(n + 1) rather than q +- 2 eps
bool command_winners      # only rules with a command (and the empty rule) win an action
bool tie_break            # tied guesses are ranked by the actions' next most relevant rules
uint32 consolidate        # from this many slices learned (the empty rule's updates) on, greedy
uint32 pessimism          # once consolidating, an action is valued by the lowest q of its this
                          # many most relevant rules (0 or 1: its winner's)
float64 support           # once consolidating, an action is a candidate only if a rule that
                          # singles it out (its command sets every leg that can move) has at
                          # least this fraction of the updates of the best-supported action's
# Several robots (the learner's robots parameter): how far the learner has taken each robot's
# slices, so that a gait acting with the latest rules waits when its robot runs too far ahead of
# it (the gait's max_lead) instead of the learner losing slices. Empty with one robot (`slice`).
string[] robots           # the robots' namespaces (without slashes), as the learner names them
uint64[] robots_next      # each robot's next slice to learn from (its slices before it are taken;
                          # 0 until the learner has taken a slice of the robot's run)
# Snapshots: what the learner's rules started from, so that a recording can be explained. YAML:
# file (the rule file it resumed from at its start), rules and slices_learned (the file's then),
# learner (its parameters); empty on increments, "{}" after a start from the initial controller
# with the learner's parameters only.
string origin
