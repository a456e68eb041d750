"""Who drives: the ``Agent`` protocol, the brake baseline and the privileged expert."""

from sumodrive.harness.agents.base import Agent, AgentError, BrakeAgent, agent_name
from sumodrive.harness.agents.expert import ExpertAgent

__all__ = ["Agent", "AgentError", "BrakeAgent", "ExpertAgent", "agent_name"]
