"""sumodrive: closed-loop evaluation of vision-based end-to-end driving policies on SUMO.

The installed package holds the project's folders under one import name: ``sumodrive.harness``
(``harness/``: the simulator, the closed loop, runs, collection, the CLI), ``sumodrive.model``
(``model/``: CIL++ and its training), ``sumodrive.render`` (``render/``: the rasterizer) and
``sumodrive.sumo_scenarios`` (``sumo_scenarios/``: towns, weathers, suites).
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError as _NotInstalled
from importlib.metadata import version as _version
from pathlib import Path as _Path

# In a source tree (a checkout, editable or on PYTHONPATH) the folders are this folder's siblings:
# the sub-packages are looked for there first, so that ``sumodrive.harness`` is always the
# ``harness/`` of the checkout whose ``sumodrive/`` was imported (a worktree on PYTHONPATH runs its
# own code, not the editable install's). An installed wheel holds them inside this folder.
_HERE = _Path(__file__).resolve().parent
if not any((_HERE / f).is_dir() for f in ("harness", "model", "render")) and any(
    (_HERE.parent / f / "__init__.py").is_file() for f in ("harness", "model", "render")
):
    __path__.append(str(_HERE.parent))

try:
    __version__ = _version("sumodrive")
except _NotInstalled:  # a source tree that was never installed
    __version__ = "0+unknown"

#: The Python API (``sumodrive/api.py``) and the types an agent of your own works with, imported
#: on first use so that ``import sumodrive`` stays light.
_API = {
    "evaluate": "sumodrive.api",
    "run_episode": "sumodrive.api",
    "make_env": "sumodrive.api",
    "RunReport": "sumodrive.harness.runs.runner",
    "load_suite": "sumodrive.harness.core.config",
    "SumodriveError": "sumodrive.harness.core.errors",
    "Agent": "sumodrive.harness.agents.base",
    "Sensors": "sumodrive.harness.core.types",
    "CameraSpec": "sumodrive.harness.core.types",
    "EpisodeInfo": "sumodrive.harness.core.types",
    "Observation": "sumodrive.harness.core.types",
    "Control": "sumodrive.harness.core.types",
}
__all__ = ["__version__", *_API]


def __getattr__(name: str):
    if name in _API:
        from importlib import import_module

        return getattr(import_module(_API[name]), name)
    raise AttributeError(f"module 'sumodrive' has no attribute {name!r}")
