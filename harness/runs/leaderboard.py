"""``simulation_results.json`` as the CARLA Leaderboard of each scoring version writes it.

The file is the one a Leaderboard run leaves behind, so the Leaderboard's own tools read ours:
its statistics manager (``leaderboard/utils/statistics_manager.py``) and, for 2.x,
``scripts/merge_statistics.py``. What differs between the versions (facts read from the
``leaderboard-1.0``, ``leaderboard-2.0`` and ``leaderboard-2.1`` branches of
carla-simulator/leaderboard and the matching scenario_runner branches):

* **record keys** — 1.0: ``route_id``, ``index``, ``status``, ``infractions`` (9 lists), ``scores``,
  ``meta``; 2.x: ``index``, ``route_id``, ``status``, ``num_infractions``, ``infractions`` (12
  lists: 2.0 added min speed, yield to an emergency vehicle, scenario timeouts), ``scores``
  (rounded to 6 digits), ``meta`` (rounded to 3);
* **status** — 1.0: ``Completed`` or ``Failed - <reason>``; 2.x: ``Perfect`` (completed with no
  infraction), ``Completed`` or ``Failed - <reason>``; reasons ``Agent timed out``,
  ``Agent deviated from the route``, ``Agent got blocked``, ``Agent crashed``,
  ``Simulation crashed`` (NoCrash's collision ending keeps ours, ``Failed - Collision``); an agent
  call over ``--agent-timeout`` is ``Agent crashed``, as the Leaderboard's agent watchdog ends a
  hung agent (its ``Agent timed out`` is the route timeout);
* **infractions per km** in the global record — 1.0: the sum over routes of each route's count ÷
  its driven km (routes with RC 0 left out); 2.x: the total count ÷ the total driven km (floor
  0.001 km), and ``outside_route_lanes`` the km driven outside the lanes (from the metres in each
  message: the 9th word, which is why the wording matters);
* **values / labels** — 1.0: 12, formatted ``{:.3f}``; 2.x: 15 (adds yield to emergency
  vehicles, scenario timeouts, min speed), ``str`` of the rounded figure;
* **entry status** — 1.0: ``Finished``, ``Finished with agent errors`` (any record's status
  holds "Agent"); 2.x: ``Finished``, ``Crashed`` (a simulation crash), ``Invalid`` (no sensors);
  in both ``Started`` while planned episodes are missing (the file is rewritten after every
  episode, as the Leaderboard rewrites its checkpoint).

Locations in the messages (``at (x=.., y=.., z=..)``, each rounded to 3 digits, as the criteria of
ScenarioRunner's leaderboard branches format them) are in CARLA's frame, the frame of the agent's
global plan: CARLA's (x, y) is SUMO's (x, -y); ``infractions.csv`` keeps SUMO's.

Route ids are ``RouteScenario_<route>_rep<k>`` in every version, unique per (route, weather, seed):
``k`` numbers the run's (weather, seed) pairs in the suite's weather order, then by seed, so that
records sorted by (route, rep) — the 2.x sort — are in ``episodes.csv`` order. ``meta`` also holds
``weather``, ``seed`` and ``route_index`` (the Leaderboard keeps extra keys it does not know).
The global figures are computed here with the Leaderboard's own arithmetic and order, so its
statistics code recomputes them equal from our records.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence

import pandas as pd

#: Our event types -> the Leaderboard's infraction keys (route_timeout: our ``timeout``).
LB_KEY = {
    "collision_layout": "collisions_layout",
    "collision_pedestrian": "collisions_pedestrian",
    "collision_vehicle": "collisions_vehicle",
    "red_light": "red_light",
    "stop_sign": "stop_infraction",
    "outside_route_lanes": "outside_route_lanes",
    "min_speed": "min_speed_infractions",
    "yield_emergency_vehicle": "yield_emergency_vehicle_infractions",
    "scenario_timeout": "scenario_timeouts",
    "route_deviation": "route_dev",
    "agent_blocked": "vehicle_blocked",
    "timeout": "route_timeout",
}
#: The infraction lists of a record, in each version's order.
RECORD_KEYS = {
    "lb1": ("collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light", "stop_infraction",
            "outside_route_lanes", "route_dev", "route_timeout", "vehicle_blocked"),
    "lb2": ("collisions_layout", "collisions_pedestrian", "collisions_vehicle", "red_light", "stop_infraction",
            "outside_route_lanes", "min_speed_infractions", "yield_emergency_vehicle_infractions",
            "scenario_timeouts", "route_dev", "vehicle_blocked", "route_timeout"),
}  # fmt: skip
RECORD_KEYS["lb21"] = RECORD_KEYS["lb2"]
_LB1_LABELS = (
    "Avg. driving score", "Avg. route completion", "Avg. infraction penalty", "Collisions with pedestrians",
    "Collisions with vehicles", "Collisions with layout", "Red lights infractions", "Stop sign infractions",
    "Off-road infractions", "Route deviations", "Route timeouts", "Agent blocked",
)  # fmt: skip
#: The global ``labels`` of each version; ``values`` follow ``VALUE_KEYS`` in the same order.
LABELS = {
    "lb1": _LB1_LABELS,
    "lb2": (*_LB1_LABELS, "Yield emergency vehicles infractions", "Scenario timeouts", "Min speed infractions"),
}
LABELS["lb21"] = LABELS["lb2"]
_LB1_VALUE_KEYS = ("collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light", "stop_infraction",
                   "outside_route_lanes", "route_dev", "route_timeout", "vehicle_blocked")  # fmt: skip
VALUE_KEYS = {
    "lb1": _LB1_VALUE_KEYS,
    "lb2": (*_LB1_VALUE_KEYS, "yield_emergency_vehicle_infractions", "scenario_timeouts", "min_speed_infractions"),
}
VALUE_KEYS["lb21"] = VALUE_KEYS["lb2"]
#: Our episode status -> the Leaderboard's failure reason.
FAILURE_REASONS = {
    "Failed - Timeout": "Agent timed out",
    "Failed - Agent blocked": "Agent got blocked",
    "Failed - Route deviation": "Agent deviated from the route",
}
_AGENT_ERROR, _SIMULATION_ERROR = "Failed - Agent error", "Failed - Simulation error"
#: an agent call over ``--agent-timeout``: the Leaderboard's agent watchdog raises inside the agent's
#: call, which its scenario manager turns into an ``AgentError``: the record says "Agent crashed"
#: ("Agent timed out" is its *route* timeout, our ``Failed - Timeout``)
_AGENT_TIMEOUT = "Failed - Agent call timed out"
_ROUND_DIGITS, _ROUND_DIGITS_SCORE = 3, 6


def sensor_icons(cameras: int, privileged: bool) -> list[str]:
    """The Leaderboard's sensor icons of an agent: ``carla_camera`` per camera, the speedometer
    (every agent is given its speed) and, for a privileged agent, ``carla_opendrive_map`` (the
    Leaderboard's map sensor, the nearest thing it has to ground truth)."""
    return ["carla_camera"] * cameras + ["carla_speedometer"] + (["carla_opendrive_map"] if privileged else [])


def route_ids(episodes: pd.DataFrame, pairs: Sequence[tuple[str, int]] | None = None) -> list[str]:
    """``RouteScenario_<route>_rep<k>`` per row of ``episodes``; ``k`` is the index of the row's
    (weather, seed) in ``pairs`` (default: the pairs of ``episodes`` in row order of first sight)."""
    rows = list(zip(episodes["route_id"], episodes["weather"], episodes["seed"], strict=True))
    if pairs is None:
        pairs = list(dict.fromkeys((str(w), int(s)) for _, w, s in rows))
    rep = {(str(w), int(s)): k for k, (w, s) in enumerate(pairs)}
    return [f"RouteScenario_{int(r)}_rep{rep[(str(w), int(s))]}" for r, w, s in rows]


def leaderboard_status(status: str, num_infractions: int, version: str) -> str:
    """The record status the Leaderboard of ``version`` writes for one of our episode statuses."""
    if status == "Completed":
        return "Perfect" if version != "lb1" and num_infractions == 0 else "Completed"
    if status.startswith((_AGENT_ERROR, _AGENT_TIMEOUT)):
        return "Failed - Agent crashed"
    if status.startswith(_SIMULATION_ERROR):
        return "Failed - Simulation crashed"
    reason = FAILURE_REASONS.get(status)
    return f"Failed - {reason}" if reason else status


def carla_xy(x: float, y: float) -> tuple[float, float]:
    """A point of SUMO's network frame (x east, y north: ``infractions.csv``) in CARLA's (x east,
    y south: the agent's plan, the Leaderboard's messages)."""
    return float(x), 0.0 - float(y)  # (0.0 - 0.0 is 0.0, not -0.0)


def _at(e: Mapping) -> str:
    """`` at (x=.., y=.., z=..)`` as the Leaderboard's criteria write a location: CARLA's frame, each
    coordinate rounded to 3 digits (z: the ground, 0)."""
    x, y = carla_xy(e["x"], e["y"])
    return f"at (x={round(x, 3)}, y={round(y, 3)}, z=0.0)"


def infraction_message(e: Mapping, completed_m: float) -> str:
    """The Leaderboard's message for one event (``e`` a row of ``infractions.csv``).
    ``completed_m``: the route distance the episode completed (the outside-lanes metres are its
    percentage of it)."""
    kind, other = e["type"], e.get("other", "")
    if kind.startswith("collision_"):
        what = {"collision_pedestrian": "walker.pedestrian", "collision_vehicle": "vehicle",
                "collision_layout": "static.prop"}[kind]  # fmt: skip
        return f"Agent collided against object with type={what} and id={other} {_at(e)}"
    if kind == "red_light":
        return f"Agent ran a red light {other} {_at(e)}"
    if kind == "stop_sign":
        return f"Agent ran a stop with id={other} {_at(e)}"
    if kind == "outside_route_lanes":
        pct = float(e["value"])
        return (f"Agent went outside its route lanes for about {round(pct / 100.0 * completed_m, 3)} meters "
                f"({round(pct, 2)}% of the completed route)")  # fmt: skip
    if kind == "route_deviation":
        return f"Agent deviated from the route {_at(e)}"
    if kind == "timeout":
        return "Route timeout."
    if kind == "agent_blocked":
        return f"Agent got blocked {_at(e)}"
    if kind == "scenario_timeout":
        return "Agent timed out a scenario"
    if kind == "yield_emergency_vehicle":
        return "Agent failed to yield to an emergency vehicle"
    if kind == "min_speed":
        return f"Average speed is {round(float(e['value']), 2)}% of the surrounding traffic's one"
    raise ValueError(f"no Leaderboard message for event type {kind!r}")


def _record(i: int, route_id: str, r: Mapping, events: Iterable[Mapping], version: str) -> dict:
    keys = RECORD_KEYS[version]
    infra: dict[str, list[str]] = {k: [] for k in keys}
    completed_m = float(r["route_length_m"]) * float(r["route_completion"]) / 100.0
    for e in events:
        k = LB_KEY.get(str(e["type"]))
        if k in infra:  # scenario start / end marks are not infractions; lb1 has no min speed
            infra[k].append(infraction_message(e, completed_m))
    n = sum(len(v) for v in infra.values())
    status = leaderboard_status(str(r["status"]), n, version)
    extra = {"weather": r["weather"], "seed": int(r["seed"]), "route_index": int(r["route_id"])}
    rc, is_, ds = float(r["route_completion"]), float(r["infraction_score"]), float(r["driving_score"])
    if version == "lb1":
        return {"route_id": route_id, "index": i, "status": status, "infractions": infra,
                "scores": {"score_route": rc, "score_penalty": is_, "score_composed": ds},
                "meta": {"duration_system": float(r["duration_system_s"]), "duration_game": float(r["duration_game_s"]),
                         "route_length": float(r["route_length_m"]), **extra}}  # fmt: skip
    d, ds_ = _ROUND_DIGITS, _ROUND_DIGITS_SCORE
    return {"index": i, "route_id": route_id, "status": status, "num_infractions": n, "infractions": infra,
            "scores": {"score_route": round(rc, ds_), "score_penalty": round(is_, ds_),
                       "score_composed": round(ds, ds_)},
            "meta": {"route_length": round(float(r["route_length_m"]), d),
                     "duration_game": round(float(r["duration_game_s"]), d),
                     "duration_system": round(float(r["duration_system_s"]), d), **extra}}  # fmt: skip


def _global_lb1(records: list[dict], total: int) -> dict:
    """LB 1.0's global record (``compute_global_statistics``, same arithmetic and order)."""
    infra = {k: 0 for k in RECORD_KEYS["lb1"]}
    scores = {"score_route": 0, "score_penalty": 0, "score_composed": 0}
    meta: dict = {"total_length": 0, "duration_system": 0, "duration_game": 0}
    status = "Completed"
    for rec in records:
        for k in scores:
            scores[k] += rec["scores"][k]
        for k in ("duration_game", "duration_system"):
            meta[k] += rec["meta"][k]
        meta["total_length"] += rec["meta"]["route_length"]
        km = rec["scores"]["score_route"] / 100 * rec["meta"]["route_length"] / 1000.0
        if km != 0:  # LB 1.0 leaves out the routes with RC 0 (and cannot divide by a zero length)
            for k in infra:
                infra[k] += len(rec["infractions"][k]) / km
        if rec["status"] != "Completed":
            status = "Failed"
            meta.setdefault("exceptions", []).append([rec["route_id"], rec["index"], rec["status"]])
    std: dict = {k: 0 for k in scores}
    if records:
        for k in scores:
            scores[k] /= float(total)
        if total == 1:
            std = {k: "NaN" for k in scores}
        else:
            for rec in records:
                for k in std:
                    std[k] += math.pow(rec["scores"][k] - scores[k], 2)
            std = {k: math.sqrt(v / float(total - 1)) for k, v in std.items()}
    return {"route_id": -1, "index": -1, "status": status, "infractions": infra, "scores": scores, "meta": meta,
            "scores_std_dev": std}  # fmt: skip


def _global_lb2(records: list[dict], total: int, version: str) -> dict:
    """LB 2.x's global record (``compute_global_statistics``, same arithmetic and order)."""
    keys = RECORD_KEYS[version]
    mean = {"score_composed": 0, "score_route": 0, "score_penalty": 0}
    meta: dict = {"total_length": 0, "duration_game": 0, "duration_system": 0, "exceptions": []}
    status = "Perfect"
    for rec in records:
        for k in ("score_route", "score_penalty", "score_composed"):
            mean[k] += rec["scores"][k] / total
        meta["total_length"] += rec["meta"]["route_length"]
        meta["duration_game"] += rec["meta"]["duration_game"]
        meta["duration_system"] += rec["meta"]["duration_system"]
        result = "Failed" if "Failed" in rec["status"] else rec["status"]
        if result == "Failed":
            meta["exceptions"].append([rec["route_id"], rec["index"], rec["status"]])
            status = result
        elif status == "Perfect" and result != "Perfect":
            status = result
    mean = {k: round(v, _ROUND_DIGITS_SCORE) for k, v in mean.items()}
    std = {k: 0 for k in mean}
    if total != 1:
        for rec in records:
            for k in std:
                std[k] += math.pow(rec["scores"][k] - mean[k], 2)
        std = {k: round(math.sqrt(v / float(total - 1)), _ROUND_DIGITS) for k, v in std.items()}
    infra = {k: 0 for k in keys}
    km = 0
    for rec in records:
        km += rec["meta"]["route_length"] / 1000 * rec["scores"]["score_route"] / 100
        for k in keys:
            if k == "outside_route_lanes":
                msgs = rec["infractions"][k]
                infra[k] += float(msgs[0].split(" ")[8]) / 1000 if msgs else 0.0
            else:
                infra[k] += len(rec["infractions"][k])
    km = max(km, 0.001)
    for k in keys:
        if k != "outside_route_lanes":
            infra[k] /= km
        infra[k] = round(infra[k], _ROUND_DIGITS)
    return {"index": -1, "route_id": -1, "status": status, "infractions": infra, "scores_mean": mean,
            "scores_std_dev": std, "meta": meta}  # fmt: skip


def leaderboard_results(
    episodes: pd.DataFrame,
    infractions: pd.DataFrame,
    total: int,
    version: str,
    sensors: Sequence[str] = (),
    pairs: Sequence[tuple[str, int]] | None = None,
) -> dict:
    """``simulation_results.json`` of a run as the Leaderboard of scoring ``version`` (``lb1``,
    ``lb2``, ``lb21``) writes it: one record per row of ``episodes`` (``episodes.csv`` order),
    ``progress`` = [episodes recorded, ``total`` planned], the global record and ``values`` once
    every planned episode is recorded. ``sensors``: the Leaderboard's sensor icons of the agent;
    ``pairs``: the run's (weather, seed) pairs in order (the ``_rep<k>`` of the route ids)."""
    if version not in RECORD_KEYS:
        raise ValueError(f"unknown scoring version {version!r}; expected one of {tuple(RECORD_KEYS)}")
    groups = {k: g for k, g in infractions.groupby(["route_id", "weather", "seed"], sort=False)}
    ids = route_ids(episodes, pairs)
    records = []
    for i, (r, rid) in enumerate(zip(episodes.to_dict("records"), ids, strict=True)):
        g = groups.get((r["route_id"], r["weather"], r["seed"]))
        events = [] if g is None else g.fillna({"other": ""}).to_dict("records")
        records.append(_record(i, rid, r, events, version))
    n = len(records)
    done = n == total and n > 0
    statuses = [rec["status"] for rec in records]
    if version == "lb1":
        g = _global_lb1(records, total)
        values = [f"{g['scores'][k]:.3f}" for k in ("score_composed", "score_route", "score_penalty")]
        values += [f"{g['infractions'][k]:.3f}" for k in VALUE_KEYS[version]]
        entry = "Finished" if done else "Started"
        if done and any("Agent" in s for s in statuses):
            entry = "Finished with agent errors"
        eligible = done
    else:
        g = _global_lb2(records, total, version)
        values = [str(g["scores_mean"][k]) for k in ("score_composed", "score_route", "score_penalty")]
        values += [str(g["infractions"][k]) for k in VALUE_KEYS[version]]
        if not done:
            entry = "Started"
        elif any("Simulation crashed" in s for s in statuses):
            entry = "Crashed"
        elif not sensors:
            entry = "Invalid"  # what the Leaderboard's validation says of a file with no sensors
        else:
            entry = "Finished"
        eligible = entry == "Finished"
    return {
        "_checkpoint": {"global_record": g, "progress": [n, total], "records": records},
        "entry_status": entry,
        "eligible": eligible,
        "sensors": list(sensors),
        "values": values,
        "labels": list(LABELS[version]),
    }
