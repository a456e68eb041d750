"""The ``carla`` / ``leaderboard`` / ``srunner`` / ``agents`` modules a Leaderboard agent imports, as
far as sumodrive runs such an agent: this folder goes on ``sys.path`` only while
``harness.agents.leaderboard`` imports or calls the agent (``shim_scope``), so nothing else in the
process sees these names. Not to be imported under their ``harness.agents.leaderboard_shim.*``
names: inside, they import each other by their top-level names.
"""
