"""Route helpers of the Leaderboard (``route_manipulation``)."""
