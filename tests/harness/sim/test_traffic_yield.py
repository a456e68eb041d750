"""Standing-ego rules of the background traffic, on a fake SUMO (no simulation: fast)."""

from __future__ import annotations

import math

import numpy as np

from sumodrive.harness.agents.expert import swept_overhang_m
from sumodrive.harness.sim import traffic as T
from sumodrive.harness.sim.dynamics import VehicleParams

POS, ANGLE, SPEED = T._POSITION, T._ANGLE, T._SPEED


class _Domain:
    def __init__(self, results):
        self.results = results
        self.speed_set: dict[str, float] = {}
        self.removed: list[str] = []
        self.lanes: dict[str, tuple[str, float, list]] = {}  # vehicle -> (lane, position, next links)

    def getAllSubscriptionResults(self):
        return self.results

    def setSpeed(self, oid, speed):
        self.speed_set[oid] = speed

    def getMaxSpeed(self, oid):
        return 1.3

    def getLaneID(self, oid):  # no lanes: the look-ahead goes straight on along the heading
        return self.lanes.get(oid, ("", 0.0, []))[0]

    def getLanePosition(self, oid):
        return self.lanes[oid][1]

    def getNextLinks(self, oid):
        return self.lanes[oid][2]

    def getWaitingTime(self, oid):
        return 0.0

    def getLeader(self, oid, dist=0.0):
        return None

    def getNextEdge(self, oid):
        return self.next_edges.get(oid, "") if hasattr(self, "next_edges") else ""


class _Lanes:
    def __init__(self):
        self.links: dict[str, list[tuple]] = {}  # lane -> getLinks rows

    def getLinks(self, lane_id):
        return self.links.get(lane_id, [])


class _Simulation:
    @staticmethod
    def getTime():
        return 0.0


class _Sumo:
    TraCIException = RuntimeError
    simulation = _Simulation()

    def __init__(self, vehicles, persons):
        self.vehicle = _Domain(vehicles)
        self.person = _Domain(persons)
        self.lane = _Lanes()


def _traffic(vehicles=None, persons=None) -> T.Traffic:
    tr = T.Traffic.__new__(T.Traffic)  # no network: only the state the yielding rules use
    tr._sumo = _Sumo(vehicles or {}, persons or {})
    tr._vehicles = list(vehicles or {})
    tr._vtype = dict.fromkeys(tr._vehicles, "car")
    tr._scripted = set()
    tr._persons = list(persons or {})
    tr._held, tr._walk_speed, tr._standing_ahead = {}, {}, {}
    tr._held_vehicles, tr._hold_until, tr._links_cache = set(), {}, {}
    tr._ignoring_ego, tr.merges_unblocked = set(), 0
    tr._ped_prev, tr._dt, tr._walking_areas = {}, 0.1, {}
    tr.replaced_people: list[str] = []
    tr._replace_person = lambda pid: (tr._persons.remove(pid), tr.replaced_people.append(pid))
    yield_to_ego = tr.yield_to_ego

    def next_step(*args, **kwargs):  # each call is a new step: Traffic reads SUMO's results once per step
        tr._steps += 1
        return yield_to_ego(*args, **kwargs)

    tr.yield_to_ego = next_step
    return tr


def _angle(heading_rad: float) -> float:
    return 90.0 - math.degrees(heading_rad)  # SUMO's angle: clockwise from north


def test_a_person_held_by_a_standing_ego_is_replaced_not_released_into_it():
    # the ego at the origin heading +x; a person 2 m to its left walks towards its side (-y)
    tr = _traffic(persons={"p0": {POS: (0.0, 2.3), ANGLE: _angle(-math.pi / 2), SPEED: 1.3}})
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0)
    assert "p0" in tr._held and tr._sumo.person.speed_set["p0"] == 0.0
    tr._sumo.person.results["p0"][SPEED] = 0.0
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, T.PED_YIELD_MAX_S - 1.0, speed_mps=0.0)
    assert "p0" in tr._held  # still held: the ego still stands
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, T.PED_YIELD_MAX_S + 0.1, speed_mps=0.0)
    assert tr.replaced_people == ["p0"] and "p0" not in tr._held


def test_a_person_held_by_a_moving_ego_is_released_after_the_limit():
    tr = _traffic(persons={"p0": {POS: (0.0, 2.3), ANGLE: _angle(-math.pi / 2), SPEED: 1.3}})
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=2.0)
    assert "p0" in tr._held
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, T.PED_YIELD_MAX_S + 0.1, speed_mps=2.0)
    assert "p0" not in tr._held and tr._sumo.person.speed_set["p0"] == 1.3 and not tr.replaced_people


def test_a_person_standing_just_ahead_of_a_standing_ego_is_replaced_after_the_limit():
    # p0 straight ahead, p1 on the corner ahead right (where a right turn goes), p3 on the inside
    # corner of a right turn beside the front (town02 busy route 13 seed 0), p2 well off to the side
    persons = {
        "p0": {POS: (5.0, 0.3), ANGLE: _angle(math.pi / 2), SPEED: 0.0},
        "p1": {POS: (6.6, -1.8), ANGLE: _angle(math.pi / 2), SPEED: 0.0},
        "p2": {POS: (5.0, 3.4), ANGLE: _angle(math.pi / 2), SPEED: 0.0},
        "p3": {POS: (2.0, -2.85), ANGLE: _angle(math.pi / 2), SPEED: 0.0},
    }
    tr = _traffic(persons=persons)
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0)
    assert not tr.replaced_people
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, T.PED_YIELD_MAX_S + 0.1, speed_mps=0.0)
    assert tr.replaced_people == ["p0", "p1", "p3"]


def test_a_person_standing_ahead_is_replaced_even_when_sumo_reports_a_walking_speed():
    # SUMO reports a jammed walker's walking speed: p0 stands 2.4 m ahead of the bumper, facing
    # away, reported at 1.2 m/s but not moving from one step to the next
    persons = {"p0": {POS: (5.3, -0.5), ANGLE: _angle(-math.pi / 2), SPEED: 1.2}}
    tr = _traffic(persons=persons)
    tr._ped_prev = {"p0": (5.3, -0.5)}
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0)
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, T.PED_YIELD_MAX_S + 0.1, speed_mps=0.0)
    assert tr.replaced_people == ["p0"]
    walking = _traffic(persons={"p0": {POS: (5.3, -0.5), ANGLE: _angle(-math.pi / 2), SPEED: 1.2}})
    walking._ped_prev = {"p0": (5.3, -0.38)}  # it walked 0.12 m in the last step
    walking.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0)
    walking.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, T.PED_YIELD_MAX_S + 0.1, speed_mps=0.0)
    assert walking.replaced_people == []


def test_a_vehicle_about_to_hit_a_slow_ego_in_a_junction_stops():
    # v0 comes from the right (-y) towards the ego's side, front bumper 5 m away; v1 comes head-on
    # 12 m ahead; v2 passes far in front; v3 is ahead going the ego's way (the ego follows it)
    vehicles = {
        "v0": {POS: (0.0, -5.0), ANGLE: _angle(math.pi / 2), SPEED: 5.0},
        "v1": {POS: (12.0, 0.0), ANGLE: _angle(math.pi), SPEED: 3.0},
        "v2": {POS: (15.0, -8.0), ANGLE: _angle(math.pi / 2), SPEED: 5.0},
        "v3": {POS: (9.0, 0.0), ANGLE: _angle(0.0), SPEED: 0.0},
    }
    tr = _traffic(vehicles=vehicles)
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0, in_junction=True)
    assert tr._held_vehicles == {"v0"} and tr._sumo.vehicle.speed_set == {"v0": 0.0}
    # creeping out of the junction at 1.5 m/s: the ego now also closes on the oncoming v1
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.1, speed_mps=1.5, in_junction=True)
    assert tr._held_vehicles == {"v0", "v1"} and tr._sumo.vehicle.speed_set["v1"] == 0.0
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.2, speed_mps=T.VEH_YIELD_EGO_MPS + 1.0, in_junction=True)
    assert tr._held_vehicles == set()  # a fast ego: SUMO's own rules again, everyone released
    assert tr._sumo.vehicle.speed_set["v0"] == -1.0 and tr._sumo.vehicle.speed_set["v1"] == -1.0
    assert "v3" not in tr._sumo.vehicle.speed_set
    tr2 = _traffic(vehicles={"v0": dict(vehicles["v0"])})
    tr2.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0, in_junction=False)
    assert tr2._held_vehicles == set()  # outside junctions SUMO's own rules see the ego


def test_a_held_vehicle_stays_held_when_its_prediction_swings_off_or_it_is_already_close():
    # v0 comes from the right towards the ego's side and is held
    vehicles = {"v0": {POS: (0.0, -5.0), ANGLE: _angle(math.pi / 2), SPEED: 5.0}}
    tr = _traffic(vehicles=vehicles)
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0, in_junction=True)
    assert tr._held_vehicles == {"v0"}
    # it turns away (its straight-line prediction now misses the ego): still held for VEH_HOLD_MIN_S
    vehicles["v0"][ANGLE] = _angle(0.0)
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, T.VEH_HOLD_MIN_S - 0.1, speed_mps=0.0, in_junction=True)
    assert tr._held_vehicles == {"v0"} and tr._sumo.vehicle.speed_set["v0"] == 0.0
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, T.VEH_HOLD_MIN_S + 0.1, speed_mps=0.0, in_junction=True)
    assert tr._held_vehicles == set() and tr._sumo.vehicle.speed_set["v0"] == -1.0
    # a held vehicle whose front has reached the margin around the ego is not let go into it ...
    vehicles["v0"].update({POS: (0.0, -4.0), ANGLE: _angle(math.pi / 2)})
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 10.0, speed_mps=0.0, in_junction=True)
    vehicles["v0"][POS] = (0.0, -1.6)  # front in the margin: inside the footprint + margin now
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 20.0, speed_mps=0.0, in_junction=True)
    assert tr._held_vehicles == {"v0"}
    # ... but one the ego reaches without having held it first is not (the ego drove into it)
    tr3 = _traffic(vehicles={"v0": {POS: (0.0, -1.6), ANGLE: _angle(math.pi / 2), SPEED: 5.0}})
    tr3.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0, in_junction=True)
    assert tr3._held_vehicles == set()


def test_swept_overhang_grows_with_curvature():
    v = VehicleParams()
    out = swept_overhang_m(np.array([0.0, 1 / 30.0, 1 / 8.0]), v)
    assert out[0] < 0.01 and 0.0 < out[1] < out[2] < 1.0


def test_a_person_who_does_not_move_has_speed_zero_whatever_sumo_reports():
    # SUMO reported a jammed walker's walking speed (1.2 m/s) while it stood for minutes
    persons = {"p0": {POS: (3.0, 4.0), ANGLE: _angle(0.0), SPEED: 1.2, T._LANE_ID: "e_0"},
               "p1": {POS: (9.0, 0.0), ANGLE: _angle(0.0), SPEED: 1.3, T._LANE_ID: "e_0"}}  # fmt: skip
    tr = _traffic(persons=persons)
    tr._raised_lanes, tr._dt = frozenset(), 0.1
    tr._ped_prev = {"p0": (3.0, 4.0), "p1": (8.87, 0.0)}  # p1 walked 0.13 m in the last step
    ids, _xyz, _heading, speed, _size = tr.pedestrian_arrays()
    assert list(ids) == ["p0", "p1"]
    assert speed[0] == 0.0 and abs(speed[1] - 1.3) < 1e-9


def test_a_held_person_who_is_moved_away_is_released_and_forgotten():
    tr = _traffic(persons={"p0": {POS: (0.0, 2.3), ANGLE: _angle(-math.pi / 2), SPEED: 1.3},
                           "p1": {POS: (30.0, 30.0), ANGLE: _angle(0.0), SPEED: 1.3}})  # fmt: skip
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0)
    assert set(tr._held) == {"p0"}
    tr._sumo.person.results["p0"][POS] = (20.0, 2.3)  # far from the ego now (SUMO moved it)
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.1, speed_mps=0.0)
    assert not tr._held and tr._sumo.person.speed_set == {"p0": 1.3}


def test_the_vehicle_pre_filter_never_drops_one_that_would_be_held(monkeypatch):
    # only vehicles whose front is near enough to reach the box's half diagonal within the look-ahead
    # are tested in full: with the pre-filter keeping everything the same vehicles are held
    rng = np.random.default_rng(8)
    held = 0
    for _scene in range(300):
        vehicles = {
            f"v{i}": {POS: tuple(rng.normal(0.0, 12.0, 2)), ANGLE: float(rng.uniform(0, 360)),
                      SPEED: float(rng.choice([0.0, rng.uniform(0.0, 12.0)]))}
            for i in range(int(rng.integers(1, 30)))
        }  # fmt: skip
        ego = (0.0, 0.0, float(rng.uniform(-math.pi, math.pi)), 4.9, 2.1, 0.0)
        speed = float(rng.choice([0.0, 1.5, 4.0]))
        a = _traffic(vehicles={k: dict(v) for k, v in vehicles.items()})
        a.yield_to_ego(*ego, speed_mps=speed, in_junction=True)
        with monkeypatch.context() as m:
            m.setattr(T, "_within_reach", lambda d, r: np.ones(len(d), bool))
            b = _traffic(vehicles={k: dict(v) for k, v in vehicles.items()})
            b.yield_to_ego(*ego, speed_mps=speed, in_junction=True)
        assert a._held_vehicles == b._held_vehicles and a._hold_until == b._hold_until
        assert a._sumo.vehicle.speed_set == b._sumo.vehicle.speed_set
        held += len(a._held_vehicles)
    assert held > 20


def test_a_vehicle_turning_through_the_junction_is_predicted_along_its_lanes():
    # v0 drives north 6 m right of the ego's centre (its heading misses the ego's box) on a lane that
    # turns left through the junction across the ego's nose: held. v1 heads straight at the ego's
    # side, but its lane turns right, away, before it: not held (a straight line along its heading
    # would hold v1 and miss v0, as on a SUMO without lanes below).
    vehicles = {
        "v0": {POS: (6.0, -8.0), ANGLE: _angle(math.pi / 2), SPEED: 6.0},
        "v1": {POS: (0.0, -10.0), ANGLE: _angle(math.pi / 2), SPEED: 6.0},
    }

    def arc(cx, cy, r, a0, a1):
        a = np.linspace(a0, a1, 12)
        return np.stack([cx + r * np.cos(a), cy + r * np.sin(a)], 1)

    shapes = {
        "s_0": np.array([[6.0, -20.0], [6.0, -3.0]]),
        ":j_0_0": arc(2.0, -3.0, 4.0, 0.0, math.pi / 2),  # left: ends at (2, 1) heading west
        "w_0": np.array([[2.0, 1.0], [-30.0, 1.0]]),
        "q_0": np.array([[0.0, -20.0], [0.0, -7.0]]),
        ":j_1_0": arc(4.0, -7.0, 4.0, math.pi, math.pi / 2),  # right: ends at (4, -3) heading east
        "e_0": np.array([[4.0, -3.0], [30.0, -3.0]]),
    }

    def link(lane, via):  # a getNextLinks row
        return (lane, True, True, False, via, "G", "l", 10.0)

    lanes = {"v0": ("s_0", 12.0, [link("w_0", ":j_0_0")]), "v1": ("q_0", 10.0, [link("e_0", ":j_1_0")])}
    tr = _traffic(vehicles=vehicles)
    tr._lane_shape = shapes.__getitem__
    tr._sumo.vehicle.lanes = lanes
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0, in_junction=True)
    assert tr._held_vehicles == {"v0"}
    straight = _traffic(vehicles={k: dict(v) for k, v in vehicles.items()})
    straight.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0, in_junction=True)
    assert straight._held_vehicles == {"v1"}


def test_a_person_about_to_step_onto_a_crossing_under_the_standing_ego_is_held():
    # SUMO moves a person leaving a walking area to its crossing's own position in one step (town02
    # busy route 22 seed 12: 5.8 m, into the standing ego). p0 waits on the corner 4 m to the ego's
    # right, next onto the crossing that runs under the ego; p1, as far away, onto a crossing 15 m
    # ahead; p2 on a sidewalk.
    lane = T._LANE_ID
    persons = {
        "p0": {POS: (1.0, -4.0), ANGLE: _angle(math.pi / 2), SPEED: 0.0, lane: ":j1_w0_0"},
        "p1": {POS: (1.0, 4.0), ANGLE: _angle(-math.pi / 2), SPEED: 0.0, lane: ":j1_w1_0"},
        "p2": {POS: (1.0, -4.0), ANGLE: _angle(math.pi / 2), SPEED: 0.0, lane: "e1_0"},
    }
    tr = _traffic(persons=persons)
    tr._sumo.person.next_edges = {"p0": ":j1_c0", "p1": ":j1_c1", "p2": ":j1_c0"}
    shapes = {":j1_c0_0": np.array([[0.5, -6.0], [0.5, 6.0]]), ":j1_c1_0": np.array([[15.0, -6.0], [15.0, 6.0]])}
    tr._lane_shape = shapes.__getitem__
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, 0.0, speed_mps=0.0)
    assert set(tr._held) == {"p0"} and tr._sumo.person.speed_set == {"p0": 0.0}
    tr.yield_to_ego(0.0, 0.0, 0.0, 4.9, 2.1, T.PED_YIELD_MAX_S + 0.1, speed_mps=0.0)
    assert tr.replaced_people == ["p0"]  # the standing ego does not move off: replaced, as the others held
