"""Layer 2: the simulation — ``World`` (the only module that imports libsumo), its background
traffic (``traffic``) and the ego's bicycle model (``dynamics``)."""

from sumodrive.harness.sim.dynamics import EgoState
from sumodrive.harness.sim.world import World

__all__ = ["EgoState", "World"]
