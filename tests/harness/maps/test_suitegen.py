"""The suite generator reproduces the committed suite files byte for byte (their sha256 guards the
resume of every run folder made from them)."""

import yaml

from harness.maps.suitegen import generate_all
from sumo_scenarios import SUITES_DIR


def test_regenerated_suites_equal_the_committed_files(tmp_path):
    written = generate_all(tmp_path)
    committed = sorted(p.name for p in SUITES_DIR.glob("*.yaml"))
    assert sorted(p.name for p in written) == committed
    for p in written:
        assert p.read_bytes() == (SUITES_DIR / p.name).read_bytes(), p.name


def test_validation_suite_shares_no_route_end_with_the_tests():
    from harness.maps.mapinfo import load_map

    edge = {ln.id: ln.edge for ln in load_map("town01").drivable_lanes()}

    def ends(name):
        routes = yaml.safe_load((SUITES_DIR / f"{name}.yaml").read_text())["routes"]
        return {edge[r[k]["lane"]] for r in routes for k in ("start", "goal")}

    val = ends("validation-town01-regular")
    assert len(val) >= 12
    assert not val & ends("nocrash-town01-regular")
    val_seeds = yaml.safe_load((SUITES_DIR / "validation-town01-regular.yaml").read_text())["seeds"]
    assert not set(val_seeds) & {0, 1, 2}
