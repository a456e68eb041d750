"""The fault-injection suite: malformed inputs and damaged files against the real CLI, as a user
would try them, each in a subprocess on one tiny shared workspace (a one-route suite, a brake
run, an 18-frame dataset, the shipped checkpoint and damaged copies of each).

Expected outcome of every case (``CASES``): a non-zero exit (2), exactly one ``error:`` line on
stderr naming the problem (the words given), no ``Traceback``, and every file of the workspace
with the same bytes after as before, no file added. The signal, damaged-journal and
agent-output classes, which need a run in flight or an episode, are tested beside the runner
(``tests/harness/runs/test_runner.py``) and collection (``tests/harness/data/test_collect.py``).
``python tests/faults/test_faults.py`` lists the cases.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from sumodrive.harness.runs.agents import SHIPPED_POLICY as SHIPPED

REPO = Path(__file__).resolve().parents[2]

# Placeholders in the cases' argv, filled from the workspace: {W} the workspace folder, {suite}
# the one-route suite, {run} the brake run, {data} the dataset, {ckpt} a copy of the shipped
# checkpoint, {ep} the dataset's episode name.
CASES: list[tuple[str, str, list[str], str]] = [
    # (class, name, argv, words the one error line must hold)
    ("suite", "unknown suite name", ["evaluate", "--suite", "nope"], "valid suites"),
    ("suite", "suite file not YAML", ["evaluate", "--suite", "{W}/bad/notyaml.yaml"], "notyaml.yaml"),
    ("suite", "suite file empty", ["evaluate", "--suite", "{W}/bad/empty.yaml"], "empty.yaml"),
    ("suite", "suite file a list", ["evaluate", "--suite", "{W}/bad/list.yaml"], "expected a mapping"),
    ("suite", "suite without routes", ["evaluate", "--suite", "{W}/bad/noroutes.yaml"], "missing field 'routes'"),
    ("suite", "suite unknown field", ["evaluate", "--suite", "{W}/bad/extra.yaml"], "unknown field"),
    ("suite", "suite unknown town", ["evaluate", "--suite", "{W}/bad/town.yaml"], "field 'town'"),
    ("suite", "suite unknown density", ["evaluate", "--suite", "{W}/bad/density.yaml"], "density"),
    ("suite", "suite unknown weather", ["evaluate", "--suite", "{W}/bad/weather.yaml"], "Foggy"),
    ("suite", "suite unknown lane", ["evaluate", "--suite", "{W}/bad/lane.yaml"], "is not a drivable lane"),
    ("suite", "suite pos_m past the lane", ["evaluate", "--suite", "{W}/bad/pos.yaml"], "is outside lane"),
    ("suite", "suite negative pos_m", ["evaluate", "--suite", "{W}/bad/negpos.yaml"], "pos_m"),
    ("suite", "suite protocol unknown", ["evaluate", "--suite", "{W}/bad/protocol.yaml"], "protocol"),
    ("evaluate", "seeds with an empty item", ["evaluate", "--suite", "{suite}", "--seeds", "0,,1"], "--seeds"),
    ("evaluate", "seeds negative", ["evaluate", "--suite", "{suite}", "--seeds", "-1"], "--seeds"),
    ("evaluate", "seeds a huge range", ["evaluate", "--suite", "{suite}", "--seeds", "0-1000000000"], "more than"),
    ("evaluate", "seeds backwards", ["evaluate", "--suite", "{suite}", "--seeds", "5-1"], "backwards"),
    ("evaluate", "seeds repeated", ["evaluate", "--suite", "{suite}", "--seeds", "1,1"], "twice"),
    ("evaluate", "routes not integers", ["evaluate", "--suite", "{suite}", "--routes", "a"], "--routes"),
    ("evaluate", "route id past the suite", ["evaluate", "--suite", "{suite}", "--routes", "7"], "route"),
    ("evaluate", "unknown weather", ["evaluate", "--suite", "{suite}", "--weathers", "Foggy"], "Foggy"),
    ("evaluate", "negative workers", ["evaluate", "--suite", "{suite}", "--workers", "-1"], "--workers"),
    ("evaluate", "unknown agent module", ["evaluate", "--suite", "{suite}", "--agent", "nomodule:Agent"], "agent"),
    ("evaluate", "agent class missing", ["evaluate", "--suite", "{suite}", "--agent", "harness.agents:Nope"], "Nope"),
    ("evaluate", "checkpoint path missing", ["evaluate", "--suite", "{suite}", "--agent", "{W}/none.pt"], "none.pt"),
    ("evaluate", "checkpoint a text file", ["evaluate", "--suite", "{suite}", "--agent", "{W}/bad/text.pt"],
     "text.pt"),
    ("evaluate", "checkpoint truncated", ["evaluate", "--suite", "{suite}", "--agent", "{W}/bad/truncated.pt"],
     "truncated.pt"),
    ("evaluate", "checkpoint of another appearance", ["evaluate", "--suite", "{suite}", "--agent",
                                                      "{W}/bad/appearance.pt"], "appearance"),
    ("evaluate", "unreachable Ray head", ["evaluate", "--suite", "{suite}", "--agent", "brake", "--backend", "ray",
                                          "--ray-address", "127.0.0.1:9", "--out", "{W}/rayrun"], "cannot reach"),
    ("evaluate", "agent module raising at import", ["evaluate", "--suite", "{suite}", "--agent", "agent_raises:Agent",
                                                    "--out", "{W}/agentrun"], "its import raised RuntimeError: boom"),
    ("evaluate", "agent module not Python", ["evaluate", "--suite", "{suite}", "--agent", "agent_syntax:Agent", "--out",
                                             "{W}/agentrun"], "its import raised SyntaxError"),
    ("evaluate", "agent module exiting at import", ["evaluate", "--suite", "{suite}", "--agent", "agent_exits:Agent",
                                                    "--out", "{W}/agentrun"], "its import called sys.exit(0)"),
    ("evaluate", "agent constructor exiting", ["evaluate", "--suite", "{suite}", "--agent", "agent_exit_init:Agent",
                                               "--out", "{W}/agentrun"], "it called sys.exit(0)"),
    ("evaluate", "device unknown", ["evaluate", "--suite", "{suite}", "--device", "tpu"], "--device"),
    ("evaluate", "device cuda without cuda", ["evaluate", "--suite", "{suite}", "--device", "cuda"], "cuda"),
    ("evaluate", "out is a file", ["evaluate", "--suite", "{suite}", "--agent", "brake", "--out", "{W}/file.txt"],
     "is a file"),
    ("evaluate", "out is a dataset", ["evaluate", "--suite", "{suite}", "--agent", "brake", "--out", "{data}"],
     "holds a dataset"),
    ("evaluate", "out holds another suite's run", ["evaluate", "--suite", "quickstart", "--agent", "brake", "--out",
                                                   "{run}"], "suite"),
    ("evaluate", "out holds another agent's run", ["evaluate", "--suite", "{suite}", "--agent", "expert", "--out",
                                                   "{run}"], "agent"),
    ("evaluate", "out holds a damaged manifest", ["evaluate", "--suite", "{suite}", "--agent", "brake", "--out",
                                                  "{W}/badrun"], "manifest.json is damaged"),
    ("evaluate", "manifest field deleted", ["evaluate", "--suite", "{suite}", "--agent", "brake", "--out",
                                            "{W}/noroutes_run"], "manifest.json: field 'routes' is missing"),
    ("evaluate", "manifest list made a string", ["evaluate", "--suite", "{suite}", "--agent", "brake", "--out",
                                                 "{W}/strseeds_run"], "field 'seeds' must be a valid list"),
    ("collect", "out is a run folder", ["collect", "--out", "{run}", "--hours", "0.001"], "holds an evaluation run"),
    ("collect", "out is a file", ["collect", "--out", "{W}/file.txt", "--hours", "0.001"], "is a file"),
    ("collect", "hours zero", ["collect", "--out", "{W}/new", "--hours", "0"], "--hours"),
    ("collect", "hours negative", ["collect", "--out", "{W}/new", "--hours", "-1"], "--hours"),
    ("collect", "unknown town", ["collect", "--out", "{W}/new", "--hours", "0.001", "--town", "town99"], "town99"),
    ("collect", "unknown density", ["collect", "--out", "{W}/new", "--hours", "0.001", "--density", "jam"], "jam"),
    ("collect", "unknown weather", ["collect", "--out", "{W}/new", "--hours", "0.001", "--weathers", "Foggy"],
     "Foggy"),
    ("collect", "image size zero", ["collect", "--out", "{W}/new", "--hours", "0.001", "--image-size", "0"],
     "--image-size"),
    ("collect", "other image size than the data", ["collect", "--out", "{data}", "--hours", "0.001", "--image-size",
                                                   "48", "--density", "empty"], "--image-size 32"),
    ("collect", "noise injection above 1", ["collect", "--out", "{W}/new", "--hours", "0.001", "--noise-injection",
                                            "2"], "noise"),
    ("collect", "driver checkpoint missing", ["collect", "--out", "{W}/new", "--hours", "0.001", "--driver",
                                              "{W}/none.pt", "--beta", "0.5"], "none.pt"),
    ("collect", "beta above 1", ["collect", "--out", "{W}/new", "--hours", "0.001", "--driver", "{ckpt}", "--beta",
                                 "2"], "--beta"),
    ("collect", "driver with noise injection", ["collect", "--out", "{W}/new", "--hours", "0.001", "--driver",
                                                "{ckpt}", "--noise-injection", "0.1"], "noise"),
    ("collect", "workers zero", ["collect", "--out", "{W}/new", "--hours", "0.001", "--workers", "0"], "--workers"),
    ("train", "data folder missing", ["train", "--data", "{W}/nowhere", "--out", "{W}/t"], "nowhere"),
    ("train", "data is a run folder", ["train", "--data", "{run}", "--out", "{W}/t"], "is an evaluation run folder"),
    ("train", "NaN label", ["train", "--data", "{W}/bad/nan_data", "--out", "{W}/t"], "not a finite number"),
    ("train", "word in a number column", ["train", "--data", "{W}/bad/word_data", "--out", "{W}/t"],
     "not a finite number"),
    ("train", "short row", ["train", "--data", "{W}/bad/short_data", "--out", "{W}/t"], "not a finite number"),
    ("train", "truncated frame image", ["train", "--data", "{W}/bad/png_data", "--out", "{W}/t"], "cannot read"),
    ("train", "empty frames table", ["train", "--data", "{W}/bad/empty_data", "--out", "{W}/t"], "cannot be read"),
    ("train", "epochs zero", ["train", "--data", "{data}", "--out", "{W}/t", "--epochs", "0"], "epochs"),
    ("train", "batch size zero", ["train", "--data", "{data}", "--out", "{W}/t", "--batch-size", "0"], "batch"),
    ("train", "frame stride zero", ["train", "--data", "{data}", "--out", "{W}/t", "--frame-stride", "0"],
     "stride"),
    ("train", "standstill keep zero", ["train", "--data", "{data}", "--out", "{W}/t", "--standstill-keep", "0"],
     "standstill"),
    ("train", "hours zero", ["train", "--data", "{data}", "--out", "{W}/t", "--hours", "0"], "hours"),
    ("train", "unknown weather", ["train", "--data", "{data}", "--out", "{W}/t", "--weathers", "Foggy"], "Foggy"),
    ("train", "backbone weights missing", ["train", "--data", "{data}", "--out", "{W}/t", "--backbone-weights",
                                           "{W}/none.pth"], "none.pth"),
    ("train", "device unknown", ["train", "--data", "{data}", "--out", "{W}/t", "--device", "tpu"], "--device"),
    ("train", "weathers matching no episode", ["train", "--data", "{data}", "--out", "{W}/t", "--weathers",
                                               "HardRainNoon"], "no episode"),
    ("replay", "not a run folder", ["replay", "{W}/nowhere", "--episode", "0:ClearNoon:0"], "not a run folder"),
    ("replay", "episode malformed", ["replay", "{run}", "--episode", "zero"], "ROUTE:WEATHER:SEED"),
    ("replay", "episode not in the run", ["replay", "{run}", "--episode", "0:ClearNoon:9"], "no episode"),
    ("replay", "damaged step log", ["replay", "{W}/badlog", "--episode", "0:ClearNoon:0", "--check"], "is damaged"),
    ("replay", "manifest list made a string", ["replay", "{W}/strseeds_run", "--episode", "0:ClearNoon:0"],
     "field 'seeds' must be a valid list"),
    ("replay", "video without .mp4", ["replay", "{run}", "--episode", "0:ClearNoon:0", "--video", "{W}/v"],
     ".mp4"),
    ("replay", "fcd without .xml", ["replay", "{run}", "--episode", "0:ClearNoon:0", "--fcd", "{W}/f.csv"], ".xml"),
    ("rescore", "not a run folder", ["rescore", "{W}/nowhere", "--scoring", "lb2"], "not a run folder"),
    ("rescore", "garbage row in episodes.csv", ["rescore", "{W}/badtable", "--scoring", "lb2"],
     "episodes.csv is damaged"),
    ("rescore", "episodes.csv cut mid-line", ["rescore", "{W}/cuttable", "--scoring", "lb2"], "cut short"),
    ("rescore", "infractions.csv a word for a number", ["rescore", "{W}/badevent", "--scoring", "lb2"],
     "field 'time_s'"),
    ("render", "unknown town", ["render", "--town", "town99", "--out", "{W}/r"], "valid towns"),
    ("render", "unknown weather", ["render", "--weather", "Foggy", "--out", "{W}/r"], "valid weathers"),
    ("render", "unknown density", ["render", "--density", "jam", "--out", "{W}/r"], "jam"),
    ("render", "out is a file", ["render", "--out", "{W}/file.txt"], "is a file"),
    ("render", "export scene not glb", ["render", "--out", "{W}/r", "--export-scene", "{W}/s.obj"], ".glb"),
    ("masks", "frame malformed", ["masks", "{data}", "--frame", "nope", "--out", "{W}/m.png"], "EPISODE:FRAME"),
    ("masks", "frame past the episode", ["masks", "{data}", "--frame", "{ep}:999", "--out", "{W}/m.png"],
     "has frames"),
    ("masks", "more rows than the episode has", ["masks", "{data}", "--frame", "{ep}:10", "--out", "{W}/m.png",
                                                 "--n-frames", "10"], "rows, not 10"),
    ("masks", "rows zero", ["masks", "{data}", "--frame", "{ep}:0", "--out", "{W}/m.png", "--n-frames", "0"],
     "--n-frames"),
    ("masks", "out not png", ["masks", "{data}", "--frame", "{ep}:0", "--step", "1", "--out", "{W}/m.jpg"],
     ".png"),
    ("attention", "checkpoint missing", ["attention", "{W}/none.pt", "--data", "{data}", "--frame", "{ep}:0",
                                         "--out", "{W}/a.png"], "none.pt"),
    ("attention", "frame malformed", ["attention", "{ckpt}", "--data", "{data}", "--frame", "x", "--out",
                                      "{W}/a.png"], "EPISODE:FRAME"),
    ("train-masks", "data folder missing", ["train-masks", "--data", "{W}/nowhere", "--out", "{W}/u"], "nowhere"),
    ("train-masks", "epochs zero", ["train-masks", "--data", "{data}", "--out", "{W}/u", "--epochs", "0"], "epochs"),
]  # fmt: skip


def _cli(*argv: str, cwd: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(REPO), "PYTHONDONTWRITEBYTECODE": "1"}  # an agent module: no __pycache__
    return subprocess.run([sys.executable, "-m", "sumodrive", *argv], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=300)  # fmt: skip


def _tree(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}  # fmt: skip


def _damaged_copy(data: Path, out: Path, edit) -> None:
    shutil.copytree(data, out)
    table = next((out / "episodes").iterdir()) / "frames.csv"
    table.write_text(edit(table.read_text()))


def _set(text: str, row: int, column: str, value: str) -> str:
    lines = text.splitlines()
    fields = lines[row].split(",")
    fields[lines[0].split(",").index(column)] = value
    lines[row] = ",".join(fields)
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def workspace(tmp_path_factory) -> Path:
    """The tiny shared workspace, built once through the CLI itself."""
    w = tmp_path_factory.mktemp("faults")
    raw = yaml.safe_load((REPO / "sumo_scenarios" / "suites" / "quickstart.yaml").read_text())
    raw["routes"] = raw["routes"][:1]
    (w / "suite.yaml").write_text(yaml.safe_dump(raw))
    assert _cli("evaluate", "--suite", "suite.yaml", "--agent", "brake", "--out", "run", "--workers", "0",
                "--no-progress", cwd=w).returncode == 0  # fmt: skip
    assert _cli("collect", "--out", "data", "--town", "town01", "--density", "empty", "--hours", "0.0005",
                "--image-size", "32", "--max-episode-s", "2", "--no-progress", cwd=w).returncode == 0  # fmt: skip
    shutil.copy(SHIPPED, w / "ckpt.pt")
    (w / "file.txt").write_text("a user's file\n")
    # module agents that fail while imported or built (``python -m`` finds them in the working folder)
    (w / "agent_raises.py").write_text("raise RuntimeError('boom')\n")
    (w / "agent_syntax.py").write_text("class Agent(:\n")
    (w / "agent_exits.py").write_text("import sys\nsys.exit(0)\n")
    (w / "agent_exit_init.py").write_text("import sys\n\n\nclass Agent:\n    def __init__(self):\n"
                                          "        sys.exit(0)\n")
    bad = w / "bad"
    bad.mkdir()
    suites = {
        "notyaml": "routes: [unclosed\n", "empty": "", "list": "- 1\n- 2\n",
        "noroutes": yaml.safe_dump({k: v for k, v in raw.items() if k != "routes"}),
        "extra": yaml.safe_dump({**raw, "colour": "red"}), "town": yaml.safe_dump({**raw, "town": "town99"}),
        "density": yaml.safe_dump({**raw, "density": "jam"}), "weather": yaml.safe_dump({**raw, "weathers": ["Foggy"]}),
        "protocol": yaml.safe_dump({**raw, "protocol": "carla"}),
    }  # fmt: skip
    route = raw["routes"][0]
    for name, end in (("lane", {"lane": "nowhere_0"}), ("pos", {"pos_m": 5000.0}), ("negpos", {"pos_m": -3.0})):
        suites[name] = yaml.safe_dump({**raw, "routes": [{**route, "start": {**route["start"], **end}}]})
    for name, text in suites.items():
        (bad / f"{name}.yaml").write_text(text)
    (bad / "text.pt").write_text("not a checkpoint\n")
    (bad / "truncated.pt").write_bytes(SHIPPED.read_bytes()[:4096])
    _appearance_checkpoint(bad / "appearance.pt")
    _damaged_copy(w / "data", bad / "nan_data", lambda t: _set(t, 3, "steer", "nan"))
    _damaged_copy(w / "data", bad / "word_data", lambda t: _set(t, 2, "speed_mps", "fast"))
    _damaged_copy(w / "data", bad / "short_data", lambda t: "\n".join(
        [*t.splitlines()[:4], t.splitlines()[4].rsplit(",", 9)[0], *t.splitlines()[5:]]) + "\n")  # fmt: skip
    _damaged_copy(w / "data", bad / "empty_data", lambda t: "")
    shutil.copytree(w / "data", bad / "png_data")
    png = sorted(next((bad / "png_data" / "episodes").iterdir()).glob("rgb_central_*.png"))[3]
    png.write_bytes(png.read_bytes()[:100])
    shutil.copytree(w / "run", w / "badrun")
    (w / "badrun" / "manifest.json").write_text('{"suite": ')
    shutil.copytree(w / "run", w / "badlog")
    next((w / "badlog" / "steps").glob("*.csv.gz")).write_bytes(b"\x1f\x8b\x08garbage")
    for name, edit in (("noroutes_run", lambda m: m.pop("routes")), ("strseeds_run", lambda m: m.update(seeds="0"))):
        shutil.copytree(w / "run", w / name)
        manifest = json.loads((w / name / "manifest.json").read_text())
        edit(manifest)
        (w / name / "manifest.json").write_text(json.dumps(manifest))
    shutil.copytree(w / "run", w / "cuttable")
    text = (w / "cuttable" / "episodes.csv").read_text()
    (w / "cuttable" / "episodes.csv").write_text(text[: text.index("\n") + 40])
    shutil.copytree(w / "run", w / "badevent")
    lines = (w / "badevent" / "infractions.csv").read_text().splitlines()
    lines[1] = _set("\n".join(lines), 1, "time_s", "soon").splitlines()[1]
    (w / "badevent" / "infractions.csv").write_text("\n".join(lines) + "\n")
    shutil.copytree(w / "run", w / "badtable")
    lines = (w / "badtable" / "episodes.csv").read_text().splitlines()
    lines[1] = _set("\n".join(lines), 1, "seed", "x?").splitlines()[1]
    (w / "badtable" / "episodes.csv").write_text("\n".join(lines) + "\n")
    return w


def _appearance_checkpoint(path: Path) -> None:
    """The shipped checkpoint re-written as if trained on another renderer version."""
    from sumodrive.model.checkpoint import read_checkpoint, save_checkpoint
    from sumodrive.model.cilpp import CILpp

    contents = read_checkpoint(SHIPPED)
    model = CILpp(contents.config)
    model.load_state_dict(contents.state_dict)
    meta = {k: v for k, v in contents.meta.items() if k not in ("config", "command_codes")}
    meta["appearance_version"] = int(meta["appearance_version"]) + 100
    save_checkpoint(path, model, contents.config, meta, contents.extra_state or None)


def _fill(arg: str, w: Path) -> str:
    ep = next((w / "data" / "episodes").iterdir()).name
    return arg.format(W=w, suite=w / "suite.yaml", run=w / "run", data=w / "data", ckpt=w / "ckpt.pt", ep=ep)


@pytest.mark.parametrize(("kind", "name", "argv", "words"), CASES, ids=[f"{c[0]}: {c[1]}" for c in CASES])
def test_bad_input_is_one_error_line_and_touches_nothing(kind, name, argv, words, workspace):
    before = _tree(workspace)
    r = _cli(*[_fill(a, workspace) for a in argv], cwd=workspace)
    lines = [ln for ln in r.stderr.splitlines() if "error:" in ln]
    assert r.returncode == 2, f"exit {r.returncode}: {r.stderr[-800:]}"
    assert "Traceback" not in r.stderr, r.stderr[-800:]
    assert len(lines) == 1 and words in lines[0], r.stderr[-800:]
    assert _tree(workspace) == before, "the refused command changed or added files"


if __name__ == "__main__":
    for kind, name, argv, _words in CASES:
        print(f"{kind:<12} {name:<40} sumodrive {' '.join(argv)}")
    print(f"{len(CASES)} cases")
