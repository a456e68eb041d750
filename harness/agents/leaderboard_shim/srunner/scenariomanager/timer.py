"""``GameTime``: the simulation clock as a Leaderboard agent reads it, set by sumodrive each step."""

from __future__ import annotations

import datetime


class GameTime:
    """Class-level clock: ``get_time()`` [s] since the episode started, ``get_frame()`` the step."""

    _current_game_time = 0.0
    _carla_time = 0.0
    _last_frame = 0
    _platform_timestamp = 0.0
    _init = False

    @staticmethod
    def tick(time_s: float, frame: int) -> None:
        """Set by sumodrive before each agent call."""
        GameTime._current_game_time = GameTime._carla_time = float(time_s)
        GameTime._last_frame = int(frame)
        GameTime._platform_timestamp = datetime.datetime.now().timestamp()
        GameTime._init = True

    @staticmethod
    def restart() -> None:
        GameTime._current_game_time = GameTime._carla_time = 0.0
        GameTime._last_frame = 0
        GameTime._init = False

    @staticmethod
    def get_time() -> float:
        return GameTime._current_game_time

    @staticmethod
    def get_carla_time() -> float:
        return GameTime._carla_time

    @staticmethod
    def get_wallclocktime() -> datetime.datetime:
        return datetime.datetime.now()

    @staticmethod
    def get_frame() -> int:
        return GameTime._last_frame
