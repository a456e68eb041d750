"""A non-editable install carries the scenario data: build the wheel and look inside."""

import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_ships_scenarios(tmp_path):
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--no-deps",
            "--no-build-isolation",
            "-q",
            str(ROOT),
            "-w",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    wheel = next(tmp_path.glob("sumodrive-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    shipped = [*(ROOT / "sumo_scenarios").rglob("*"), *(ROOT / "model" / "policies").glob("*")]
    expected = {p.relative_to(ROOT).as_posix() for p in shipped if p.is_file() and "__pycache__" not in p.parts}
    assert expected and expected <= names, sorted(expected - names)[:5]
    for pkg in ("harness/sim/world.py", "harness/eval/criteria/__init__.py", "render/raster.py", "model/cilpp.py"):
        assert pkg in names
    # the Leaderboard shim ships inside the package, never as top-level carla / leaderboard / ...
    shim = "harness/agents/leaderboard_shim/"
    for mod in ("carla/__init__.py", "leaderboard/autoagents/autonomous_agent.py", "srunner/scenariomanager/timer.py",
                "agents/navigation/local_planner.py", "leaderboard/utils/route_manipulation.py"):  # fmt: skip
        assert shim + mod in names
    assert not [n for n in names if n.split("/")[0] in ("carla", "leaderboard", "srunner", "agents")]
