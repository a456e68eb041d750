"""sumodrive's stand-in for the CARLA Leaderboard package, as far as an agent imports it."""
