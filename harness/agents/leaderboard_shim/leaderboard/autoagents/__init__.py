"""The Leaderboard's agent base class (``autonomous_agent``)."""
