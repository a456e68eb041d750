"""The installed package: the wheel carries the scenario data and puts nothing but ``sumodrive`` on
the import path; ``python -m sumodrive`` and ``--version``; a Leaderboard agent folder with its own
``model.py`` and ``utils.py`` (names our folders had before they installed under ``sumodrive``)
drives with them."""

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "tests" / "harness" / "runs" / "lb_agent_example.py"


def test_wheel_ships_scenarios_under_the_one_import_name(tmp_path):
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", str(ROOT),
                        "-w", str(tmp_path)], capture_output=True, text=True)  # fmt: skip
    assert r.returncode == 0, r.stderr
    wheel = next(tmp_path.glob("sumodrive-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    tops = {n.split("/")[0] for n in names if not n.split("/")[0].endswith(".dist-info")}
    assert tops == {"sumodrive"}, sorted(tops)
    shipped = [*(ROOT / "sumo_scenarios").rglob("*"), *(ROOT / "model" / "policies").glob("*")]
    expected = {f"sumodrive/{p.relative_to(ROOT).as_posix()}" for p in shipped
                if p.is_file() and "__pycache__" not in p.parts}  # fmt: skip
    assert expected and expected <= names, sorted(expected - names)[:5]
    for pkg in ("__init__.py", "__main__.py", "harness/sim/world.py", "harness/eval/criteria/__init__.py",
                "harness/agents/leaderboard_shim/carla/__init__.py", "render/raster.py", "model/cilpp.py"):  # fmt: skip
        assert f"sumodrive/{pkg}" in names
    # every sub-package of every folder is in the wheel (setup.py finds them; none forgotten)
    folders = [p.parent for d in ("harness", "model", "render", "sumo_scenarios")
               for p in (ROOT / d).rglob("__init__.py")]  # fmt: skip
    missing = [f for f in folders if f"sumodrive/{f.relative_to(ROOT).as_posix()}/__init__.py" not in names]
    assert not missing, missing
    # the Leaderboard shim's carla / leaderboard / srunner / agents stay inside the package
    entry = next(n for n in names if n.endswith(".dist-info/entry_points.txt"))
    assert "sumodrive = sumodrive.harness.cli:main" in zipfile.ZipFile(wheel).read(entry).decode()


def test_python_m_sumodrive_and_version(tmp_path):
    from importlib.metadata import version

    import sumodrive

    script = Path(sys.executable).with_name("sumodrive")  # the console script of this environment
    for argv in ([sys.executable, "-m", "sumodrive", "--version"], [str(script), "--version"]):
        r = subprocess.run(argv, cwd=tmp_path, capture_output=True, text=True)
        assert r.returncode == 0 and r.stdout.strip() == f"sumodrive {version('sumodrive')}", (r.stdout, r.stderr)
    assert sumodrive.__version__ == version("sumodrive")
    # outside the source tree the old folder names are not importable: only sumodrive is ours
    probe = "import importlib.util as u; print([n for n in ('harness', 'model', 'render') if u.find_spec(n)])"
    r = subprocess.run([sys.executable, "-c", probe], cwd=tmp_path, capture_output=True, text=True)
    assert r.stdout.strip() == "[]", r.stdout + r.stderr


def test_a_leaderboard_agent_with_its_own_model_and_utils_modules_drives(tmp_path):
    folder = tmp_path / "my_agent"
    folder.mkdir()
    shutil.copy(EXAMPLE, folder / "model.py")  # the agent's network module, named as TransFuser-style agents name it
    (folder / "utils.py").write_text("def tag():\n    return 'from the agent folder'\n")
    (folder / "agent.py").write_text(
        "from model import ExampleAgent  # this folder's model.py, not sumodrive's\n"
        "from utils import tag\n\n\n"
        "def get_entry_point():\n    return 'FolderAgent'\n\n\n"
        "class FolderAgent(ExampleAgent):\n"
        "    def setup(self, path_to_conf_file):\n"
        "        super().setup(path_to_conf_file)\n"
        "        assert tag() == 'from the agent folder'\n"
    )
    out = tmp_path / "run"
    r = subprocess.run([sys.executable, "-m", "sumodrive", "evaluate", "--suite", "quickstart", "--routes", "0",
                        "--seeds", "0", "--agent", f"leaderboard:{folder / 'agent.py'}:{tmp_path / 'calls.jsonl'}",
                        "--out", str(out), "--workers", "1", "--no-progress", "--no-sensor-rules"],  # (its seg camera)
                       cwd=tmp_path, capture_output=True, text=True, timeout=600)  # fmt: skip
    assert r.returncode == 0, r.stderr
    row = pd.read_csv(out / "episodes.csv").iloc[0]
    assert row.status == "Completed" and row.route_completion == 100.0, row.to_dict()
