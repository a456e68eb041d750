"""Leaderboard and NoCrash scores from recorded events: pure functions, no state.

* Route Completion (RC, 0-100) comes from ``harness.eval.criteria.RouteProgress``.
* Infraction Score (IS, 0-1) per scoring version (``SCORING_VERSIONS``):

  - ``lb1`` / ``lb2`` multiplicative: IS = prod(coefficient ** count) * (1 - pct / 100), lb2 also
    multiplies ``0.7 + 0.3 * p / 100`` for each failed min-speed checkpoint (``min_speed`` event,
    ``value`` = p in %). lb1 has no min-speed criterion.
  - ``lb21`` additive: IS = (1 - pct / 100) / (1 + sum of weights), min speed weighing
    ``0.4 * (1 - p / 100)`` per checkpoint.

  ``pct`` is the % of the completed route distance driven outside the route lanes. Route
  deviation, timeout and agent blocked carry no penalty. LB2.0's scenario-timeout and
  yield-to-emergency-vehicle terms have no scenarios here (counts stay zero).
* Driving Score DS = max(RC * IS, 0) per route; aggregates average the per-route DS.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from sumodrive.harness.core.config import PROTOCOLS
from sumodrive.harness.eval.criteria import COLLISION_TYPES, EVENT_TYPES, Event
from sumodrive.harness.eval.profiles import SCORING_VERSIONS

#: Multiplicative coefficients (LB1.0 and LB2.0). The two scenario terms exist only in lb2.
PENALTY_COEFFICIENTS = {
    "lb1": {
        "collision_pedestrian": 0.50,
        "collision_vehicle": 0.60,
        "collision_layout": 0.65,
        "red_light": 0.70,
        "stop_sign": 0.80,
    },
    "lb2": {
        "collision_pedestrian": 0.50,
        "collision_vehicle": 0.60,
        "collision_layout": 0.65,
        "red_light": 0.70,
        "stop_sign": 0.80,
        "scenario_timeout": 0.70,
        "yield_emergency_vehicle": 0.70,
    },
}
#: Additive weights (LB2.1); min speed is 0.4 * (1 - p / 100) per checkpoint.
PENALTY_WEIGHTS = {
    "collision_pedestrian": 1.0,
    "collision_vehicle": 0.7,
    "collision_layout": 0.6,
    "red_light": 0.4,
    "stop_sign": 0.25,
    "scenario_timeout": 0.4,
    "yield_emergency_vehicle": 0.4,
}
MIN_SPEED_WEIGHT = 0.4

STATUS_COMPLETED = "Completed"
STATUS_COLLISION = "Failed - Collision"
STATUS_TIMEOUT = "Failed - Timeout"
STATUS_BLOCKED = "Failed - Agent blocked"
STATUS_DEVIATION = "Failed - Route deviation"
_TERMINAL_STATUS = {
    "timeout": STATUS_TIMEOUT,
    "agent_blocked": STATUS_BLOCKED,
    "route_deviation": STATUS_DEVIATION,
}


def _check_version(version: str) -> None:
    if version not in SCORING_VERSIONS:
        raise ValueError(f"unknown scoring version {version!r}; expected one of {SCORING_VERSIONS}")


def infraction_score_from_counts(
    counts: Mapping[str, int],
    version: str,
    outside_lanes_pct: float = 0.0,
    min_speed_pcts: Sequence[float] = (),
) -> float:
    """IS in [0, 1] from per-type counts, the outside-lanes % and the p (%) of each failed
    min-speed checkpoint. Types without a penalty in ``version`` are ignored."""
    _check_version(version)
    lanes = 1.0 - float(np.clip(outside_lanes_pct, 0.0, 100.0)) / 100.0
    p = np.clip(np.asarray(min_speed_pcts, dtype=float), 0.0, 100.0)
    if version == "lb21":
        total = sum(w * counts.get(k, 0) for k, w in PENALTY_WEIGHTS.items())
        total += float(np.sum(MIN_SPEED_WEIGHT * (1.0 - p / 100.0)))
        return lanes / (1.0 + total)
    score = 1.0
    for kind, coefficient in PENALTY_COEFFICIENTS[version].items():
        score *= coefficient ** counts.get(kind, 0)
    if version == "lb2":
        score *= float(np.prod(0.7 + 0.3 * p / 100.0))
    return score * lanes


def event_counts(events: Iterable[Event]) -> dict[str, int]:
    """Count of each of ``EVENT_TYPES`` (zeros included)."""
    c = Counter(e.type for e in events)
    return {t: c.get(t, 0) for t in EVENT_TYPES}


def outside_lanes_pct_of(events: Iterable[Event]) -> float:
    """The outside-lanes % recorded in ``outside_route_lanes`` events (summed, at most 100)."""
    return min(100.0, sum(e.value for e in events if e.type == "outside_route_lanes"))


def infraction_score(events: Sequence[Event], version: str, outside_lanes_pct: float | None = None) -> float:
    """IS of an episode's events. ``outside_lanes_pct`` defaults to the value carried by its
    ``outside_route_lanes`` events."""
    pct = outside_lanes_pct_of(events) if outside_lanes_pct is None else outside_lanes_pct
    min_speed = [e.value for e in events if e.type == "min_speed"]
    return infraction_score_from_counts(event_counts(events), version, pct, min_speed)


def driving_score(route_completion_pct: float, infraction_score: float) -> float:
    """DS = max(RC * IS, 0), in 0-100."""
    return max(route_completion_pct * infraction_score, 0.0)


def episode_status(
    events: Sequence[Event], route_completion_pct: float, protocol: str, goal_reached: bool | None = None
) -> str:
    """One of the five status strings.

    NoCrash: any collision ends the episode -> ``Failed - Collision``. Otherwise reaching the goal
    (default: RC >= 100) is ``Completed``, and a failed route is named after its earliest
    terminating event (timeout, agent blocked, route deviation). Raises ``ValueError`` for an
    unfinished route with no terminating event.
    """
    if protocol not in PROTOCOLS:
        raise ValueError(f"unknown protocol {protocol!r}; expected one of {PROTOCOLS}")
    if protocol == "nocrash" and any(e.type in COLLISION_TYPES for e in events):
        return STATUS_COLLISION
    reached = route_completion_pct >= 100.0 if goal_reached is None else goal_reached
    if reached:
        return STATUS_COMPLETED
    terminal = [e for e in events if e.type in _TERMINAL_STATUS]
    if not terminal:
        raise ValueError("route not completed and no timeout, agent_blocked or route_deviation event")
    return _TERMINAL_STATUS[min(terminal, key=lambda e: e.time_s).type]


@dataclass(frozen=True)
class EpisodeScore:
    """Scores of one episode: ``rc`` route completion %, ``is_`` infraction score 0-1, ``ds``
    driving score 0-100, ``counts`` per event type, ``outside_lanes_pct`` %."""

    rc: float
    is_: float
    ds: float
    success: bool
    status: str
    counts: dict[str, int] = field(default_factory=dict)
    outside_lanes_pct: float = 0.0

    def as_row(self) -> dict[str, object]:
        """Flat record: ``rc``, ``is``, ``ds``, ``success``, ``status``, ``outside_lanes_pct`` and
        one count column per event type (the columns ``aggregate_per_seed`` reads by default)."""
        row: dict[str, object] = {
            "rc": self.rc,
            "is": self.is_,
            "ds": self.ds,
            "success": self.success,
            "status": self.status,
            "outside_lanes_pct": self.outside_lanes_pct,
        }
        row.update(self.counts)
        return row


def score_episode(
    events: Sequence[Event],
    route_completion_pct: float,
    protocol: str,
    version: str,
    goal_reached: bool | None = None,
) -> EpisodeScore:
    """Score one episode. Success: ``leaderboard`` = Completed (RC 100); ``nocrash`` = goal
    reached with no collision (``goal_reached`` defaults to RC >= 100)."""
    events = list(events)
    pct = outside_lanes_pct_of(events)
    is_ = infraction_score(events, version, pct)
    status = episode_status(events, route_completion_pct, protocol, goal_reached)
    return EpisodeScore(
        rc=float(route_completion_pct),
        is_=is_,
        ds=driving_score(route_completion_pct, is_),
        success=status == STATUS_COMPLETED,
        status=status,
        counts=event_counts(events),
        outside_lanes_pct=pct,
    )


# ---------------------------------------------------------------------------------------------
# Aggregation
# ---------------------------------------------------------------------------------------------

SUMMARY_METRICS = ("SR", "DS", "RC", "IS")


def aggregate_per_seed(
    episodes: pd.DataFrame,
    seed_col: str = "seed",
    success_col: str = "success",
    ds_col: str = "ds",
    rc_col: str = "rc",
    is_col: str = "is",
) -> pd.DataFrame:
    """Per-seed figures over all of a seed's episodes (one row each).

    Returns a frame indexed by seed with ``SR`` (100 x mean success), ``DS``, ``RC``, ``IS``
    (means of the per-episode values) and ``n_episodes``.
    """
    g = episodes.groupby(seed_col, sort=True)
    out = pd.DataFrame(
        {
            "SR": 100.0 * g[success_col].mean(),
            "DS": g[ds_col].mean(),
            "RC": g[rc_col].mean(),
            "IS": g[is_col].mean(),
            "n_episodes": g.size(),
        }
    )
    return out.astype({"SR": float, "DS": float, "RC": float, "IS": float})


def summarise(per_seed: pd.DataFrame) -> pd.DataFrame:
    """Mean and sample standard deviation (n - 1) of the per-seed figures.

    Returns a frame indexed by metric (``SR``, ``DS``, ``RC``, ``IS``) with ``mean``, ``std``
    (NaN with a single seed) and ``n_seeds``.
    """
    cols = list(SUMMARY_METRICS)
    return pd.DataFrame(
        {
            "mean": per_seed[cols].mean(),
            "std": per_seed[cols].std(ddof=1),
            "n_seeds": len(per_seed),
        }
    )


def infractions_per_km(
    counts: Mapping[str, float], route_length_m: Sequence[float], route_completion_pct: Sequence[float]
) -> dict[str, float]:
    """Total count of each type / driven km, where driven km = sum(route_length * RC / 100) / 1000
    with a floor of 0.001 km (LB2.0)."""
    km = float(np.sum(np.asarray(route_length_m, float) * np.asarray(route_completion_pct, float))) / 1e5
    km = max(km, 0.001)
    return {k: float(v) / km for k, v in counts.items()}
