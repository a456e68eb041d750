"""Write ``lb1.json``, ``lb2.json`` and ``lb21.json``: the results file each CARLA Leaderboard
version's own statistics code writes for the hand-made episodes of ``episodes.json``.

Run once by hand (the outputs are committed as test data; nothing of the Leaderboard is)::

    python make_fixtures.py LB_ROOT

where ``LB_ROOT/<v>`` for v in 1.0, 2.0, 2.1 holds, from the ``leaderboard-<v>`` branches of
carla-simulator/leaderboard and carla-simulator/scenario_runner, ``leaderboard/utils/
statistics_manager.py``, ``leaderboard/utils/checkpoint_tools.py`` and ``srunner/scenariomanager/
traffic_events.py`` (with empty ``__init__.py`` files), and ``dictor`` and ``requests`` are
importable. Each episode's events become Leaderboard traffic events with the messages the
Leaderboard's criteria write (their formats, written out here), the route scores are computed by
the Leaderboard's ``compute_route_statistics`` and the global record by its own global code.
"""

from __future__ import annotations

import importlib
import json
import math
import sys
from pathlib import Path
from types import SimpleNamespace

HERE = Path(__file__).resolve().parent
SENSORS = ["carla_camera", "carla_camera", "carla_camera", "carla_speedometer"]


class Loc:
    """Just what the statistics code asks of a carla.Location."""

    def __init__(self, x, y=0.0, z=0.0):
        self.x, self.y, self.z = x, y, z

    def __sub__(self, o):
        return Loc(self.x - o.x, self.y - o.y, self.z - o.z)

    def length(self):
        return math.sqrt(self.x**2 + self.y**2 + self.z**2)


def message(e: dict, completed_m: float) -> str:
    # the events' x, y are sumodrive's (SUMO's frame); the Leaderboard's criteria write CARLA's: y mirrored
    at = f"at (x={round(e['x'], 3)}, y={round(0.0 - e['y'], 3)}, z=0.0)"
    t = e["type"]
    if t.startswith("collision_"):
        what = {"collision_pedestrian": "walker.pedestrian", "collision_vehicle": "vehicle",
                "collision_layout": "static.prop"}[t]  # fmt: skip
        return f"Agent collided against object with type={what} and id={e['other']} {at}"
    if t == "red_light":
        return f"Agent ran a red light {e['other']} {at}"
    if t == "stop_sign":
        return f"Agent ran a stop with id={e['other']} {at}"
    if t == "outside_route_lanes":
        metres = round(e["value"] / 100.0 * completed_m, 3)
        pct = round(e["value"], 2)
        return f"Agent went outside its route lanes for about {metres} meters ({pct}% of the completed route)"
    if t == "agent_blocked":
        return f"Agent got blocked {at}"
    if t == "min_speed":
        return f"Average speed is {round(e['value'], 2)}% of the surrounding traffic's one"
    raise ValueError(t)


def load(root: Path, version: str):
    for name in [m for m in sys.modules if m.split(".")[0] in ("leaderboard", "srunner")]:
        del sys.modules[name]
    sys.path.insert(0, str(root / version))
    try:
        sm = importlib.import_module("leaderboard.utils.statistics_manager")
        te = importlib.import_module("srunner.scenariomanager.traffic_events")
    finally:
        sys.path.pop(0)
    return sm, te


def events_of(ep: dict, te, lb1: bool) -> tuple[list, bool]:
    T = te.TrafficEventType
    kinds = {"collision_vehicle": T.COLLISION_VEHICLE, "collision_pedestrian": T.COLLISION_PEDESTRIAN,
             "collision_layout": T.COLLISION_STATIC, "red_light": T.TRAFFIC_LIGHT_INFRACTION,
             "stop_sign": T.STOP_INFRACTION, "outside_route_lanes": T.OUTSIDE_ROUTE_LANES_INFRACTION,
             "agent_blocked": T.VEHICLE_BLOCKED}  # fmt: skip
    if not lb1:
        kinds["min_speed"] = T.MIN_SPEED_INFRACTION
    completed_m = ep["route_length_m"] * ep["route_completion"] / 100.0
    out, timed_out = [], False
    for e in ep["events"]:
        if e["type"] == "timeout":
            timed_out = True
            continue
        if e["type"] not in kinds:
            continue
        d = {"percentage": e["value"]} if e["type"] in ("outside_route_lanes", "min_speed") else {}
        if lb1:
            out.append(te.TrafficEvent(kinds[e["type"]], message(e, completed_m), d))
        else:
            out.append(te.TrafficEvent(kinds[e["type"]], 0, message(e, completed_m), d))
    rc = {"route_completed": ep["route_completion"]}
    if lb1:
        out.append(te.TrafficEvent(T.ROUTE_COMPLETION, "", rc))
        if ep["route_completion"] >= 100:
            out.append(te.TrafficEvent(T.ROUTE_COMPLETED, "Destination was successfully reached", {}))
    else:
        out.append(te.TrafficEvent(T.ROUTE_COMPLETION, 0, "", rc))
    return out, timed_out


def route_id(ep: dict, spec: dict) -> str:
    return f"RouteScenario_{ep['route_id']}_rep{spec['seeds'].index(ep['seed'])}"


def make_lb1(root: Path, spec: dict, path: Path) -> None:
    sm, te = load(root, "1.0")
    path.unlink(missing_ok=True)
    episodes = spec["episodes"]
    total = len(episodes)
    stats = sm.StatisticsManager()
    for i, ep in enumerate(episodes):
        stats.set_route(route_id(ep, spec), i)
        events, timed_out = events_of(ep, te, lb1=True)
        node = SimpleNamespace(list_traffic_events=events)
        timeout = SimpleNamespace(timeout=timed_out)
        stats.set_scenario(SimpleNamespace(timeout_node=timeout, get_criteria=lambda n=node: [n]))
        config = SimpleNamespace(index=i, trajectory=[Loc(0.0), Loc(ep["route_length_m"])])
        rec = stats.compute_route_statistics(config, ep["duration_system_s"], ep["duration_game_s"], "")
        stats.save_record(rec, i, str(path))
    data = json.loads(path.read_text())
    data["_checkpoint"]["progress"] = [total, total]  # what the route indexer's save_state writes
    path.write_text(json.dumps(data))
    sm.StatisticsManager.save_sensors(SENSORS, str(path))
    glob = stats.compute_global_statistics(total)
    sm.StatisticsManager.save_global_record(glob, SENSORS, total, str(path))


def make_lb2(root: Path, version: str, spec: dict, path: Path) -> None:
    sm, te = load(root, version)
    path.unlink(missing_ok=True)
    episodes = spec["episodes"]
    total = len(episodes)
    stats = sm.StatisticsManager(str(path), str(path.with_suffix(".live.txt")))
    stats.save_progress(0, total)
    for i, ep in enumerate(episodes):
        stats.create_route_data(route_id(ep, spec), i)
        events, timed_out = events_of(ep, te, lb1=False)
        node = SimpleNamespace(events=events)
        route = [(SimpleNamespace(location=Loc(0.0)), 4), (SimpleNamespace(location=Loc(ep["route_length_m"])), 4)]
        stats.set_scenario(SimpleNamespace(route=route, timeout_node=SimpleNamespace(timeout=timed_out),
                                           get_criteria=lambda n=node: [n]))  # fmt: skip
        stats.compute_route_statistics(i, ep["duration_system_s"], ep["duration_game_s"], "")
        stats.remove_scenario()
    stats.save_sensors(SENSORS)
    stats.save_progress(total, total)
    stats.compute_global_statistics()
    stats.validate_and_write_statistics(True, False)


def main() -> None:
    root = Path(sys.argv[1])
    spec = json.loads((HERE / "episodes.json").read_text())
    make_lb1(root, spec, HERE / "lb1.json")
    make_lb2(root, "2.0", spec, HERE / "lb2.json")
    make_lb2(root, "2.1", spec, HERE / "lb21.json")
    for v in ("lb1", "lb2", "lb21"):
        print(v, json.loads((HERE / f"{v}.json").read_text())["values"])


if __name__ == "__main__":
    main()
