"""Rule constants that the checks of an episode and the privileged expert must agree on."""

STOPPED_SPEED_MPS = 0.1  # [m/s] below this the ego counts as stopped (stop sign, blocked, LB2.0)
REAR_SEGMENT_TAIL_M = 1.0  # [m] the red-light rule's rear segment reaches this far behind the tail
