"""Layer 6: runs of many episodes — what ``--agent`` names (``agents``, the one place that imports
``model``), the runner and its backends (``runner``), the result files (``results``), replay and
video (``replay``, ``video``), the ``sumodrive render`` tool (``render_tool``) and the HTML report of
run folders (``report``, drawn by ``report_figures``; matplotlib is imported only there)."""

from sumodrive.harness.runs.agents import DEFAULT_AGENT, resolve_agent
from sumodrive.harness.runs.replay import replay
from sumodrive.harness.runs.results import EpisodeKey, rescore
from sumodrive.harness.runs.runner import RunConfig, RunReport, evaluate

__all__ = ["DEFAULT_AGENT", "EpisodeKey", "RunConfig", "RunReport", "evaluate", "replay", "rescore", "resolve_agent"]
