import math

import numpy as np
import pandas as pd
import pytest

from sumodrive.harness.eval.criteria import EVENT_TYPES, Event
from sumodrive.harness.eval.scoring import (
    SCORING_VERSIONS,
    aggregate_per_seed,
    driving_score,
    episode_status,
    event_counts,
    infraction_score,
    infraction_score_from_counts,
    infractions_per_km,
    score_episode,
    summarise,
)


def ev(kind: str, t: float = 1.0, value: float = 0.0) -> Event:
    return Event(t, kind, value=value)


# Two vehicle collisions, one pedestrian, one red light, 10 % outside lanes, two failed min-speed
# checkpoints at p = 50 %.
MIXED = [
    ev("collision_vehicle"),
    ev("collision_vehicle", 2.0),
    ev("collision_pedestrian", 3.0),
    ev("red_light", 4.0),
    ev("outside_route_lanes", 9.0, value=10.0),
    ev("min_speed", 5.0, value=50.0),
    ev("min_speed", 6.0, value=50.0),
]


def test_lb1_multiplicative_ignores_min_speed():
    # 0.6^2 * 0.5 * 0.7 * (1 - 0.1) = 0.1134
    assert infraction_score(MIXED, "lb1") == pytest.approx(0.1134)


def test_lb2_adds_min_speed_factor_per_checkpoint():
    # 0.1134 * (0.7 + 0.3 * 0.5)^2 = 0.1134 * 0.7225 = 0.0819315
    assert infraction_score(MIXED, "lb2") == pytest.approx(0.0819315)


def test_lb21_additive():
    # sum w = 2 * 0.7 + 1.0 + 0.4 + 2 * 0.4 * (1 - 0.5) = 3.2;  IS = 0.9 / 4.2
    assert infraction_score(MIXED, "lb21") == pytest.approx(0.9 / 4.2)


def test_stop_sign_and_layout():
    events = [ev("stop_sign"), ev("collision_layout")]
    assert infraction_score(events, "lb1") == pytest.approx(0.8 * 0.65)
    assert infraction_score(events, "lb2") == pytest.approx(0.52)
    assert infraction_score(events, "lb21") == pytest.approx(1 / 1.85)


def test_outside_lanes_factor_explicit_and_from_events():
    assert infraction_score([], "lb1", outside_lanes_pct=25.0) == pytest.approx(0.75)
    assert infraction_score([], "lb21", outside_lanes_pct=25.0) == pytest.approx(0.75)
    assert infraction_score([ev("outside_route_lanes", value=40.0)], "lb2") == pytest.approx(0.6)
    # An explicit pct overrides the events' value.
    assert infraction_score([ev("outside_route_lanes", value=40.0)], "lb2", 0.0) == 1.0


def test_terminations_carry_no_penalty():
    events = [ev("route_deviation"), ev("timeout"), ev("agent_blocked")]
    for version in SCORING_VERSIONS:
        assert infraction_score(events, version) == 1.0
    assert infraction_score([], "lb1") == 1.0


def test_scenario_terms_only_count_where_defined():
    counts = {"scenario_timeout": 1, "yield_emergency_vehicle": 1}
    assert infraction_score_from_counts(counts, "lb1") == 1.0
    assert infraction_score_from_counts(counts, "lb2") == pytest.approx(0.49)
    assert infraction_score_from_counts(counts, "lb21") == pytest.approx(1 / 1.8)
    with pytest.raises(ValueError):
        infraction_score_from_counts({}, "lb3")


def test_event_counts_lists_every_type():
    c = event_counts(MIXED)
    assert set(c) == set(EVENT_TYPES)
    assert (c["collision_vehicle"], c["min_speed"], c["stop_sign"]) == (2, 2, 0)


def test_leaderboard_completed_with_collisions_is_success():
    s = score_episode(MIXED, 100.0, "leaderboard", "lb1")
    assert (s.status, s.success) == ("Completed", True)
    assert s.ds == pytest.approx(11.34)
    assert s.outside_lanes_pct == 10.0
    assert s.counts["collision_pedestrian"] == 1
    row = s.as_row()
    assert row["is"] == pytest.approx(0.1134) and row["red_light"] == 1


def test_nocrash_collision_fails():
    s = score_episode([ev("collision_vehicle", 5.0)], 40.0, "nocrash", "lb1")
    assert (s.status, s.success) == ("Failed - Collision", False)
    assert s.ds == pytest.approx(40.0 * 0.6)
    s = score_episode([ev("collision_vehicle", 5.0)], 100.0, "nocrash", "lb1")
    assert not s.success


def test_nocrash_goal_reached_flag():
    s = score_episode([ev("red_light")], 98.0, "nocrash", "lb1", goal_reached=True)
    assert (s.status, s.success, s.rc) == ("Completed", True, 98.0)
    assert s.ds == pytest.approx(98.0 * 0.7)


def test_failure_status_is_the_earliest_termination():
    assert episode_status([ev("timeout", 50.0)], 60.0, "leaderboard") == "Failed - Timeout"
    blocked_first = [ev("timeout", 300.0), ev("agent_blocked", 200.0)]
    assert episode_status(blocked_first, 60.0, "nocrash") == "Failed - Agent blocked"
    assert episode_status([ev("route_deviation", 3.0)], 10.0, "leaderboard") == "Failed - Route deviation"
    s = score_episode([ev("collision_vehicle"), ev("timeout", 9.0)], 50.0, "leaderboard", "lb2")
    assert (s.status, s.success) == ("Failed - Timeout", False)
    with pytest.raises(ValueError):
        episode_status([ev("red_light")], 50.0, "leaderboard")
    with pytest.raises(ValueError):
        episode_status([], 100.0, "carla")


def test_ds_is_rc_times_is_on_random_event_sets():
    rng = np.random.default_rng(0)
    penalised = ["collision_pedestrian", "collision_vehicle", "collision_layout", "red_light", "stop_sign"]
    for _ in range(200):
        events = [ev(str(k), float(t)) for t, k in enumerate(rng.choice(penalised, rng.integers(0, 6)))]
        events += [ev("min_speed", value=float(p)) for p in rng.uniform(0, 100, rng.integers(0, 3))]
        events += [ev("outside_route_lanes", value=float(rng.uniform(0, 100)))] * int(rng.integers(0, 2))
        rc = float(rng.uniform(0, 100))
        for version in SCORING_VERSIONS:
            s = score_episode(events + [ev("timeout", 99.0)], rc, "leaderboard", version)
            assert 0.0 <= s.is_ <= 1.0
            assert s.ds == pytest.approx(rc * s.is_)
            worse = infraction_score(events + [ev("collision_vehicle")], version)
            assert worse < s.is_ or s.is_ == 0.0
    assert driving_score(50.0, -0.1) == 0.0


EPISODES = pd.DataFrame(
    {
        "seed": [0, 0, 1, 1],
        "success": [True, False, True, True],
        "ds": [80.0, 20.0, 90.0, 60.0],
        "rc": [100.0, 40.0, 100.0, 100.0],
        "is": [0.8, 0.5, 0.9, 0.6],
    }
)


def test_aggregate_per_seed():
    per_seed = aggregate_per_seed(EPISODES)
    assert per_seed.index.tolist() == [0, 1]
    assert per_seed["SR"].tolist() == [50.0, 100.0]
    assert per_seed["DS"].tolist() == [50.0, 75.0]
    assert per_seed["RC"].tolist() == [70.0, 100.0]
    assert per_seed["IS"].tolist() == pytest.approx([0.65, 0.75])
    assert per_seed["n_episodes"].tolist() == [2, 2]


def test_summarise_mean_and_sample_std():
    summary = summarise(aggregate_per_seed(EPISODES))
    assert summary.loc["SR", "mean"] == 75.0
    assert summary.loc["SR", "std"] == pytest.approx(25.0 * math.sqrt(2))  # std of (50, 100), n - 1
    assert summary.loc["DS", "mean"] == 62.5  # not mean(RC) * mean(IS) = 85 * 0.7 = 59.5
    assert summary.loc["DS", "std"] == pytest.approx(12.5 * math.sqrt(2))
    assert summary.loc["IS", "mean"] == pytest.approx(0.7)
    one = summarise(aggregate_per_seed(EPISODES[EPISODES.seed == 1]))
    assert one.loc["DS", "mean"] == 75.0
    assert math.isnan(one.loc["DS", "std"])
    assert one.loc["DS", "n_seeds"] == 1


def test_infractions_per_km():
    # Driven: 1000 m * 100 % + 2000 m * 50 % = 2 km.
    per_km = infractions_per_km({"collision_vehicle": 3, "red_light": 1}, [1000.0, 2000.0], [100.0, 50.0])
    assert per_km == {"collision_vehicle": 1.5, "red_light": 0.5}
    assert infractions_per_km({"red_light": 1}, [1000.0], [0.0]) == {"red_light": 1000.0}  # 0.001 km floor
