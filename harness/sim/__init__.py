"""Layer 2: the simulation — ``World`` (the only module that imports libsumo), its background
traffic (``traffic``) and the ego's bicycle model (``dynamics``)."""

from harness.sim.dynamics import EgoState
from harness.sim.world import World

__all__ = ["EgoState", "World"]
