"""The suite generator reproduces the committed suite files byte for byte (their sha256 guards the
resume of every run folder made from them)."""

from harness.maps.suitegen import generate_all
from sumo_scenarios import SUITES_DIR


def test_regenerated_suites_equal_the_committed_files(tmp_path):
    written = generate_all(tmp_path)
    committed = sorted(p.name for p in SUITES_DIR.glob("*.yaml"))
    assert sorted(p.name for p in written) == committed
    for p in written:
        assert p.read_bytes() == (SUITES_DIR / p.name).read_bytes(), p.name
