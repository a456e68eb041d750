"""Layer 6: training data — ``sumodrive collect`` (``collect``); the format it writes is
``harness.core.dataformat``."""

from sumodrive.harness.data.collect import CollectConfig, collect, record_episode

__all__ = ["CollectConfig", "collect", "record_episode"]
