"""sumodrive's stand-in for CARLA's ``agents`` package, as far as a Leaderboard agent imports it."""
