"""The suite generator reproduces the committed suite files byte for byte (their sha256 guards the
resume of every run folder made from them)."""

import yaml

from sumodrive.harness.maps.suitegen import generate_all
from sumodrive.harness.suitegen import scenario_suites
from sumodrive.sumo_scenarios import SUITES_DIR


def test_regenerated_suites_equal_the_committed_files(tmp_path):
    written = generate_all(tmp_path) + scenario_suites(tmp_path)
    committed = sorted(p.name for p in SUITES_DIR.glob("*.yaml"))
    assert sorted(p.name for p in written) == committed
    for p in written:
        assert p.read_bytes() == (SUITES_DIR / p.name).read_bytes(), p.name


def test_validation_suite_shares_no_route_end_with_the_tests():
    from sumodrive.harness.maps.mapinfo import load_map

    edge = {ln.id: ln.edge for ln in load_map("town01").drivable_lanes()}

    def ends(name):
        routes = yaml.safe_load((SUITES_DIR / f"{name}.yaml").read_text())["routes"]
        return {edge[r[k]["lane"]] for r in routes for k in ("start", "goal")}

    val = ends("validation-town01-regular")
    assert len(val) >= 12
    assert not val & ends("nocrash-town01-regular")
    val_seeds = yaml.safe_load((SUITES_DIR / "validation-town01-regular.yaml").read_text())["seeds"]
    assert not set(val_seeds) & {0, 1, 2}


def test_the_scenario_suites_place_every_type_and_only_where_it_fits():
    from sumodrive.harness.agents.expert import route_crossings
    from sumodrive.harness.core.config import SCENARIO_TYPES, load_suite
    from sumodrive.harness.maps.mapinfo import plan_route

    suite = load_suite("leaderboard-town05-scenarios")
    assert {s.type for r in suite.routes for s in r.scenarios} == set(SCENARIO_TYPES)
    for r in suite.routes:
        route = plan_route(suite.town, r.start_lane, r.start_pos_m, r.goal_lane, r.goal_pos_m)
        crossings = route_crossings(suite.town, route)
        turns = dict(route.turns)
        for s in r.scenarios:
            if s.type in ("control_loss", "crossing_pedestrian"):  # on a stretch: no junction before it ends
                ends = s.trigger_m + (72.0 if s.type == "control_loss" else 52.0)
                assert not [c for c in crossings if s.trigger_m <= c.s_entry_m <= ends], (s, r)
                continue
            c = next(c for c in crossings if c.s_entry_m > s.trigger_m)
            assert 25.0 <= c.s_entry_m - s.trigger_m <= 35.0
            turn = turns.get(c.junction, "s")
            want = {"red_light_runner": (True, "s"), "unprotected_left": (True, "l"),
                    "right_turn_crossing": (True, "r"), "junction_crossing": (False, "s")}.get(s.type)  # fmt: skip
            if want is not None:
                assert (bool(c.tls), turn) == want, (s, c.junction)
            else:
                assert turn in ("l", "r")
