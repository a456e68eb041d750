"""Scoring profiles: every detection setting that differs between the Leaderboard versions, in one
frozen dataclass per scoring version (``lb1``, ``lb2``, ``lb21``).

An episode's checks read the profile (lane margin, collision suppression, goal radius, blocked
time); ``manifest.json`` records it as ``detection``; the CLI's ``--scoring`` choices are
``SCORING_VERSIONS``. The infraction *penalties* of each version are in ``harness.eval.scoring``:
they are what ``sumodrive rescore`` changes, while the detection settings are fixed once a run is
made. The route timeout is the suite's own rule (``Suite.timeout``: ``nocrash``, ``lb1``, ``lb2``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from sumodrive.harness.core.config import STEP_S
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.eval.criteria.collisions import CollisionSettings

LEADERBOARD_GOAL_RADIUS_M = 10.0  # [m] Leaderboard: RC 100 needs > 99 % of the route and the centre this close
NOCRASH_GOAL_RADIUS_M = 2.0  # [m] NoCrash's goal radius


@dataclass(frozen=True)
class ScoringProfile:
    """Detection settings of one scoring version.

    lane_margin_m: "outside route lanes" beyond half the lane width plus this margin [m];
    collisions: duplicate suppression of collision events;
    goal_radius_m: the route is complete (RC = 100) with the ego's centre this close to the last
      waypoint, per protocol [m];
    blocked_after_s: ``agent_blocked`` after standing (< 0.1 m/s) this long [s].
    """

    name: str
    lane_margin_m: float
    collisions: CollisionSettings
    goal_radius_m: tuple[tuple[str, float], ...] = (
        ("leaderboard", LEADERBOARD_GOAL_RADIUS_M),
        ("nocrash", NOCRASH_GOAL_RADIUS_M),
    )
    blocked_after_s: float = 180.0

    def goal_radius(self, protocol: str) -> float:
        return dict(self.goal_radius_m)[protocol]

    def detection(self, protocol: str, timeout_rule: str) -> dict:
        """The settings a run of a suite is detected with (``manifest.json``, ``detection``)."""
        return {
            "lane_margin_m": self.lane_margin_m,
            "collision_dedup_distance_m": self.collisions.dedup_distance_m,
            "collision_same_actor_s": self.collisions.same_actor_s,
            "collisions_ignored_when_stopped": self.collisions.ignore_when_stopped,
            "timeout_rule": timeout_rule,
            "agent_blocked_after_s": self.blocked_after_s,
            "goal_radius_m": self.goal_radius(protocol),
            "step_s": STEP_S,
            "protocol": protocol,
            "profile": {**asdict(self), "goal_radius_m": dict(self.goal_radius_m)},
        }


PROFILES = {
    "lb1": ScoringProfile("lb1", lane_margin_m=1.3, collisions=CollisionSettings(dedup_distance_m=3.0)),
    "lb2": ScoringProfile("lb2", lane_margin_m=0.5,
                          collisions=CollisionSettings(dedup_distance_m=5.0, ignore_when_stopped=True)),
    "lb21": ScoringProfile("lb21", lane_margin_m=0.5,
                           collisions=CollisionSettings(dedup_distance_m=5.0, ignore_when_stopped=True)),
}  # fmt: skip
SCORING_VERSIONS = tuple(PROFILES)


def get_profile(version: str) -> ScoringProfile:
    """The profile of scoring version ``version``; a ``SumodriveError`` naming the valid ones."""
    try:
        return PROFILES[version]
    except KeyError:
        raise SumodriveError(f"--scoring must be one of {', '.join(SCORING_VERSIONS)}; got {version!r}") from None
