"""Route completion and route deviation."""

from __future__ import annotations

import math

import numpy as np

from sumodrive.harness.eval.criteria.events import Event, StepState


def route_forward(waypoints: np.ndarray) -> np.ndarray:
    """(N, 2) unit forward direction of each waypoint (towards the next; the last copies the one
    before it)."""
    wp = np.asarray(waypoints, dtype=float)
    d = np.diff(wp, axis=0)
    d = np.vstack([d, d[-1:]])
    return d / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-12)


def route_cumulative_m(waypoints: np.ndarray) -> np.ndarray:
    """(N,) route length from the first waypoint to each waypoint  # [m]."""
    wp = np.asarray(waypoints, dtype=float)
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(wp, axis=0), axis=1))])


def advance_route_index(waypoints: np.ndarray, forward: np.ndarray, index: int, xy: np.ndarray, window: int = 3) -> int:
    """The last passed waypoint after the ego reached ``xy``.

    Checks waypoints ``index + 1 .. index + window``; waypoint ``j`` is passed when
    ``(xy - waypoints[j]) . forward[j] > 0``. Returns the furthest passed one, or ``index``.
    """
    hi = min(index + window + 1, len(waypoints))
    if hi <= index + 1:
        return index
    j = np.arange(index + 1, hi)
    dots = np.einsum("ij,ij->i", np.asarray(xy, dtype=float) - waypoints[j], forward[j])
    passed = np.nonzero(dots > 0.0)[0]
    return int(j[passed[-1]]) if len(passed) else index


def _completion_pct(cum_m: np.ndarray, index: int, xy: np.ndarray, goal: np.ndarray, goal_radius_m: float) -> float:
    pct = 100.0 * cum_m[index] / cum_m[-1]
    if pct > 99.0 and math.dist(xy, goal) <= goal_radius_m:
        return 100.0
    return float(pct)


class RouteProgress:
    """Route completion (RC, %) of one route, updated each step with the ego's position.

    ``waypoints`` (N, 2), N >= 2, about 1 m apart. Once RC reaches 100 it stays there.
    """

    def __init__(self, waypoints: np.ndarray, window: int = 3, goal_radius_m: float = 10.0):
        self.waypoints = np.asarray(waypoints, dtype=float)
        if self.waypoints.ndim != 2 or self.waypoints.shape[1] != 2 or len(self.waypoints) < 2:
            raise ValueError(f"waypoints must be (N >= 2, 2), got {self.waypoints.shape}")
        self.forward = route_forward(self.waypoints)
        self.cumulative_m = route_cumulative_m(self.waypoints)
        if self.cumulative_m[-1] <= 0.0:
            raise ValueError("route has zero length")
        self.window = window
        self.goal_radius_m = goal_radius_m
        self.index = 0
        self.route_completion_pct = 0.0

    @property
    def length_m(self) -> float:
        return float(self.cumulative_m[-1])

    @property
    def completed_m(self) -> float:
        """Route length up to the last passed waypoint  # [m]."""
        return float(self.cumulative_m[self.index])

    @property
    def done(self) -> bool:
        return self.route_completion_pct >= 100.0

    def update(self, xy: np.ndarray) -> float:
        """Advance with the ego at ``xy`` (2,); returns RC in %."""
        if self.done:
            return 100.0
        xy = np.asarray(xy, dtype=float)
        self.index = advance_route_index(self.waypoints, self.forward, self.index, xy, self.window)
        self.route_completion_pct = _completion_pct(
            self.cumulative_m, self.index, xy, self.waypoints[-1], self.goal_radius_m
        )
        return self.route_completion_pct


def route_completion_from_trajectory(
    waypoints: np.ndarray, trajectory_xy: np.ndarray, window: int = 3, goal_radius_m: float = 10.0
) -> float:
    """RC in % of a recorded trajectory (T, 2), the same number ``RouteProgress`` gives."""
    progress = RouteProgress(waypoints, window, goal_radius_m)
    for xy in np.asarray(trajectory_xy, dtype=float):
        if progress.update(xy) >= 100.0:
            break
    return progress.route_completion_pct


class RouteDeviationTracker:
    """Route deviation: the ego is >= ``max_distance_m`` from the next route points, or more than
    ``max_far_pct`` of the route length was driven >= ``far_distance_m`` off it."""

    def __init__(
        self,
        waypoints: np.ndarray,
        max_distance_m: float = 30.0,
        far_distance_m: float = 15.0,
        max_far_pct: float = 30.0,
        window: int = 5,
    ):
        self.waypoints = np.asarray(waypoints, dtype=float)
        self.cumulative_m = route_cumulative_m(self.waypoints)
        self.max_distance_m = max_distance_m
        self.far_distance_m = far_distance_m
        self.max_far_pct = max_far_pct
        self.window = window
        self.index = 0
        self.far_m = 0.0
        self.deviated = False

    def update(self, time_s: float, xy: np.ndarray) -> list[Event]:
        if self.deviated:
            return []
        xy = np.asarray(xy, dtype=float)
        j = np.arange(self.index, min(self.index + self.window + 1, len(self.waypoints)))
        dist = np.linalg.norm(self.waypoints[j] - xy, axis=1)
        nearest = int(j[np.argmin(dist)])
        shortest = float(dist.min())
        off = shortest >= self.max_distance_m
        if nearest > self.index:
            if shortest >= self.far_distance_m:
                self.far_m += self.cumulative_m[nearest] - self.cumulative_m[self.index]
            self.index = nearest
        if 100.0 * self.far_m / self.cumulative_m[-1] > self.max_far_pct:
            off = True
        if not off:
            return []
        self.deviated = True
        return [Event(time_s, "route_deviation", float(xy[0]), float(xy[1]), "", shortest)]


class RouteDeviationRule:
    """``route_deviation`` (``RouteDeviationTracker``) as a per-step rule."""

    def __init__(self, waypoints: np.ndarray):
        self.tracker = RouteDeviationTracker(waypoints)

    def update(self, step: StepState) -> list[Event]:
        return self.tracker.update(step.time_s, step.xy)
