"""Where a Leaderboard agent's sensor data arrive (``sensor_interface``)."""
