"""Layer 0: what every other part shares — the data types that cross package lines (``types``),
``SumodriveError`` (``errors``), atomic writes (``atomic``), the scenario configuration and the
simulation step (``config``), the dataset format (``dataformat``), code versions (``versions``)
and the rule constants the checks and the expert agree on (``rules``)."""

from sumodrive.harness.core.config import STEP_S, Suite, Weather, get_weather, load_suite
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import (
    CameraSpec,
    Control,
    EgoFacts,
    EpisodeInfo,
    NextLink,
    Observation,
    Pose,
    Sensors,
    Snapshot,
    default_rig,
)

__all__ = [
    "STEP_S", "CameraSpec", "Control", "EgoFacts", "EpisodeInfo", "NextLink", "Observation", "Pose", "Sensors",
    "Snapshot", "Suite", "SumodriveError", "Weather", "default_rig", "get_weather", "load_suite",
]  # fmt: skip
