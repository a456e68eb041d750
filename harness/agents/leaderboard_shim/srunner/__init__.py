"""sumodrive's stand-in for ScenarioRunner, as far as a Leaderboard agent imports it (``GameTime``)."""
