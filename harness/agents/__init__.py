"""Who drives: the ``Agent`` protocol, the brake baseline and the privileged expert."""

from harness.agents.base import Agent, AgentError, BrakeAgent, agent_name
from harness.agents.expert import ExpertAgent

__all__ = ["Agent", "AgentError", "BrakeAgent", "ExpertAgent", "agent_name"]
