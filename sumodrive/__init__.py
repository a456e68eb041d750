"""sumodrive: closed-loop evaluation of vision-based end-to-end driving policies on SUMO.

The installed package holds the project's folders under one import name: ``sumodrive.harness``
(``harness/``: the simulator, the closed loop, runs, collection, the CLI), ``sumodrive.model``
(``model/``: CIL++ and its training), ``sumodrive.render`` (``render/``: the rasterizer) and
``sumodrive.sumo_scenarios`` (``sumo_scenarios/``: towns, weathers, suites).
"""

from __future__ import annotations

from sumodrive.harness.cli import installed_version

__version__ = installed_version()
