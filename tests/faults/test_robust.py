"""Robust by construction (issue 26, items 2, 5, 7 and 8), against the real CLI in this process
(``harness.cli.main`` and capsys) on one tiny shared workspace (a one-route suite, a brake run,
an 18-frame dataset, a user's folder, damaged copies):

* the error boundary: every ``OSError`` (name too long, is a folder, under a file, read-only,
  a full disk during ``evaluate``/``collect``/``rescore``/``report``) is one ``error:`` line;
* our folders only: ``--out`` must be missing, empty or a folder sumodrive wrote;
* bounded numbers: every numeric flag is finite and in range, refused by the parser;
* meaningful inputs: repeats in lists, duplicate YAML keys, weather values out of range,
  degenerate routes.

Each refusal: exit 2, exactly one ``error:`` line naming the problem (the words given), no
``Traceback``, and every file of the workspace with the same bytes after as before, none added.
"""

from __future__ import annotations

import contextlib
import errno
import os
import shutil
import time
from pathlib import Path

import pytest
import yaml

from sumodrive.harness.cli import main
from sumodrive.harness.core import atomic
from sumodrive.harness.core.errors import SumodriveError
from tests.faults.workspace import build_tiny_workspace
from tests.faults.workspace import tree as _tree

LONG = "n" * 300
ROOT = os.geteuid() == 0


def _fill(arg: str, w: Path) -> str:
    return arg.format(W=w, suite=w / "suite.yaml", run=w / "run", data=w / "data", LONG=LONG)


@pytest.fixture(scope="module")
def workspace(tmp_path_factory) -> Path:
    w = tmp_path_factory.mktemp("robust")
    raw = build_tiny_workspace(w)
    (w / "dir.yaml").mkdir()
    (w / "video.mp4").mkdir()
    (w / "readonly").mkdir()
    (w / "readonly").chmod(0o555)
    bad = w / "bad"
    bad.mkdir()
    route = raw["routes"][0]
    suites = {
        "weather_twice": {**raw, "weathers": ["ClearNoon", "WetNoon", "ClearNoon"]},
        "seed_twice": {**raw, "seeds": [0, 1, 0]},
        "start_is_goal": {**raw, "routes": [{**route, "goal": route["start"]}]},
        "goal_behind_start": {**raw, "routes": [{**route, "goal": {**route["start"],
                                                                   "pos_m": route["start"]["pos_m"] / 2}}]},
    }  # fmt: skip
    for name, text in suites.items():
        (bad / f"{name}.yaml").write_text(yaml.safe_dump(text))
    (bad / "key_twice.yaml").write_text(yaml.safe_dump(raw) + "town: town02\n")
    return w


def _refused(argv: list[str], words: str, w: Path, capsys) -> str:
    before = _tree(w)
    capsys.readouterr()
    rc = main([_fill(a, w) for a in argv])
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if "error:" in ln]
    assert rc == 2, f"exit {rc}: {err[-800:]}"
    assert "Traceback" not in err, err[-800:]
    assert len(lines) == 1 and lines[0].startswith("error: ") and words in lines[0], err[-800:]
    assert _tree(w) == before, "the refused command changed or added files"
    return lines[0]


# ------------------------------------------------------------------ item 2: one error boundary

BOUNDARY = [
    ("evaluate --out name too long", ["evaluate", "--suite", "{suite}", "--agent", "brake", "--workers", "0",
                                      "--out", "{W}/{LONG}"], "use a shorter name"),
    ("collect --out name too long", ["collect", "--out", "{W}/{LONG}", "--hours", "0.001"], "use a shorter name"),
    ("render --out name too long", ["render", "--out", "{W}/{LONG}"], "use a shorter name"),
    ("suite path is a folder", ["evaluate", "--suite", "{W}/dir.yaml", "--agent", "brake"], "is a folder"),
    ("replay --video is a folder", ["replay", "{run}", "--episode", "0:ClearNoon:0", "--video", "{W}/video.mp4"],
     "is a folder"),
    ("replay --video name too long", ["replay", "{run}", "--episode", "0:ClearNoon:0", "--video",
                                      "{W}/{LONG}.mp4"], "shorter name"),
    ("replay --fcd under a file", ["replay", "{run}", "--episode", "0:ClearNoon:0", "--fcd", "{W}/file.txt/f.xml"],
     "is a file"),
    ("replay --video in a read-only folder", ["replay", "{run}", "--episode", "0:ClearNoon:0", "--video",
                                              "{W}/readonly/v.mp4"], "not writable"),
    ("masks --out under a file", ["masks", "{data}", "--frame", "x:0", "--out", "{W}/file.txt/m.png"], "is a file"),
    ("evaluate --out under a file", ["evaluate", "--suite", "{suite}", "--agent", "brake", "--out",
                                     "{W}/file.txt/run"], "is a file"),
]  # fmt: skip


@pytest.mark.parametrize(("name", "argv", "words"), BOUNDARY, ids=[getattr(c, "values", c)[0] for c in BOUNDARY])
def test_os_errors_are_one_line(name, argv, words, workspace, capsys, monkeypatch):
    if ROOT and "read-only" in name:
        # root's access(2) ignores the mode bits (CI runs as root): the OS is made to answer as it
        # does for any other user, from the bits, so that the refusal path runs here too
        from sumodrive.harness.core import folders

        real_access = os.access

        def access_by_mode(path, mode, *args, **kwargs):
            bits = os.stat(path).st_mode
            if mode & os.W_OK and not bits & 0o222:
                return False
            return real_access(path, mode, *args, **kwargs)

        monkeypatch.setattr(folders.os, "access", access_by_mode)
    _refused(argv, words, workspace, capsys)


@contextlib.contextmanager
def _full_disk(path, mode="wb"):
    """The atomic writer on a full disk: ``write`` fails with ENOSPC (an OSError without a file name)."""
    raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    yield  # pragma: no cover


FULL_DISK = [
    ("evaluate resuming a run", ["evaluate", "--suite", "{suite}", "--agent", "brake", "--workers", "0",
                                 "--seeds", "0,1", "--out", "{W}/disk/run", "--no-progress"]),
    ("collect appending a seed", ["collect", "--out", "{W}/disk/data", "--density", "empty", "--hours", "0.0005",
                                  "--image-size", "32", "--max-episode-s", "2", "--seed", "1", "--no-progress"]),
    ("rescore", ["rescore", "{W}/disk/run", "--scoring", "lb2", "--no-progress"]),
    ("report", ["report", "{W}/disk/run", "--out", "{W}/disk/report", "--no-progress"]),
]  # fmt: skip


def _full_disk_png(path, image):
    """A dataset's frame writer on a full disk (it names its file, as the real one does)."""
    raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))


@pytest.mark.parametrize(("name", "argv"), FULL_DISK, ids=[c[0] for c in FULL_DISK])
def test_a_full_disk_is_one_line_and_keeps_what_was_written(name, argv, workspace, capsys, monkeypatch):
    from sumodrive.harness.core import dataformat

    disk = workspace / "disk"
    shutil.rmtree(disk, ignore_errors=True)
    disk.mkdir()
    shutil.copytree(workspace / "run", disk / "run")
    shutil.copytree(workspace / "data", disk / "data")
    monkeypatch.setattr(atomic, "atomic_file", _full_disk)  # every results, manifest, table and image file
    monkeypatch.setattr(dataformat, "write_png", _full_disk_png)  # the frames of a dataset's episode
    line = _refused(argv, "No space left on device", workspace, capsys)
    assert "free disk space" in line and str(disk) in line  # the file that could not be written, the fix
    assert not list(disk.rglob("*.tmp")) and not list(disk.rglob(".tmp-*"))


# ------------------------------------------------------------------ item 5: our folders only

FOLDERS = [
    ("evaluate into a user's folder", ["evaluate", "--suite", "{suite}", "--agent", "brake", "--workers", "0",
                                       "--out", "{W}/kept"], "holds nothing sumodrive wrote"),
    ("collect into a user's folder", ["collect", "--out", "{W}/kept", "--hours", "0.001"],
     "holds nothing sumodrive wrote"),
    ("render into a user's folder", ["render", "--out", "{W}/kept"], "holds nothing sumodrive wrote"),
    ("train into a user's folder", ["train", "--data", "{data}", "--out", "{W}/kept"], "holds nothing sumodrive"),
    ("train into a run folder", ["train", "--data", "{data}", "--out", "{run}"], "holds an evaluation run"),
    ("train-masks into a user's folder", ["train-masks", "--data", "{data}", "--out", "{W}/kept"],
     "holds nothing sumodrive wrote"),
    ("pretrain into a user's folder", ["pretrain", "--data", "{data}", "--out", "{W}/kept"],
     "holds nothing sumodrive wrote"),
    ("pretrain into a dataset", ["pretrain", "--data", "{data}", "--out", "{data}"], "holds a dataset"),
    ("report into a user's folder", ["report", "{run}", "--out", "{W}/kept"], "holds no report"),
    ("report into a run folder, forced", ["report", "{run}", "--out", "{run}", "--force"], "holds an evaluation run"),
    ("evaluate --out empty", ["evaluate", "--out", ""], "argument --out: must name a folder"),
    ("collect --out empty", ["collect", "--out", "", "--hours", "0.001"], "argument --out: must name a folder"),
    ("train --out empty", ["train", "--data", "{data}", "--out", " "], "argument --out: must name a folder"),
    ("report --out empty", ["report", "{run}", "--out", ""], "argument --out: must name a folder"),
    ("render --out empty", ["render", "--out", ""], "argument --out: must name a folder"),
    ("masks --out empty", ["masks", "{data}", "--frame", "x:0", "--out", ""], "argument --out: must name a file"),
]  # fmt: skip


@pytest.mark.parametrize(("name", "argv", "words"), FOLDERS, ids=[c[0] for c in FOLDERS])
def test_out_must_be_new_empty_or_ours(name, argv, words, workspace, capsys):
    _refused(argv, words, workspace, capsys)


def test_folders_sumodrive_wrote_stay_usable(workspace, tmp_path, capsys):
    """Every kind of output folder, those of earlier versions and of killed runs included, is
    recognised, and ``prepare_out`` takes it for its own kind; a run resumes as before."""
    from sumodrive.harness.core import folders as F

    shutil.copytree(workspace / "run", tmp_path / "old_run")
    (tmp_path / "old_run" / "manifest.json").unlink()  # runs before manifest.json
    (tmp_path / "killed_collect" / "episodes" / ".tmp-town01_ClearNoon_empty_s0_e0").mkdir(parents=True)
    (tmp_path / "killed_train" / "tb").mkdir(parents=True)
    (tmp_path / "killed_train" / "tb" / "events.out.tfevents.1.host").write_bytes(b"")
    for name, files in (("train", ("last.pt", "metrics.csv")), ("pretrain", ("pretrain.json", "last.pt")),
                        ("render", ("rgb_left.png", "sheet.png"))):  # fmt: skip
        (tmp_path / name).mkdir()
        for f in files:
            (tmp_path / name / f).write_bytes(b"x")
    (tmp_path / "report").mkdir()
    (tmp_path / "report" / "report.json").write_text('{"kind": "report"}')
    kinds = {workspace / "run": F.RUN, tmp_path / "old_run": F.RUN, workspace / "data": F.DATASET,
             tmp_path / "killed_collect": F.DATASET, tmp_path / "killed_train": F.TRAINING,
             tmp_path / "train": F.TRAINING, tmp_path / "pretrain": F.PRETRAINING, tmp_path / "render": F.RENDER,
             tmp_path / "report": F.REPORT, workspace / "kept": None, tmp_path / "missing": None}  # fmt: skip
    for folder, kind in kinds.items():
        assert F.folder_kind(folder) == kind, folder
        if kind is not None:
            assert F.prepare_out(folder, kind) == folder
    (tmp_path / "empty").mkdir()
    assert F.prepare_out(tmp_path / "empty", F.RUN) == tmp_path / "empty"
    with pytest.raises(SumodriveError, match="empty string"):
        F.prepare_out("", F.RUN)
    rc = main(["evaluate", "--suite", str(workspace / "suite.yaml"), "--agent", "brake", "--workers", "0", "--out",
               str(tmp_path / "old_run"), "--no-progress"])  # fmt: skip
    assert rc == 0 and "1 already recorded" in capsys.readouterr().out


# ------------------------------------------------------------------ item 7: bounded numbers

NUMBERS = [
    ("collect --hours 1e9", ["collect", "--out", "{W}/new", "--hours", "1e9"], "argument --hours"),
    ("collect --hours inf", ["collect", "--out", "{W}/new", "--hours", "inf"], "argument --hours"),
    ("collect --hours nan", ["collect", "--out", "{W}/new", "--hours", "nan"], "argument --hours"),
    ("collect --max-episode-s inf", ["collect", "--out", "{W}/new", "--hours", "0.001", "--max-episode-s", "inf"],
     "argument --max-episode-s"),
    ("collect --segment-s 0", ["collect", "--out", "{W}/new", "--hours", "0.001", "--segment-s", "0"],
     "argument --segment-s"),
    ("collect --round -1", ["collect", "--out", "{W}/new", "--hours", "0.001", "--round", "-1"], "argument --round"),
    ("collect --seed 2**40", ["collect", "--out", "{W}/new", "--hours", "0.001", "--seed", str(2**40)],
     "argument --seed"),
    ("train --hours inf", ["train", "--data", "{data}", "--out", "{W}/t", "--hours", "inf"], "argument --hours"),
    ("train --loader-workers -1", ["train", "--data", "{data}", "--out", "{W}/t", "--loader-workers", "-1"],
     "argument --loader-workers"),
    ("train --threads 0", ["train", "--data", "{data}", "--out", "{W}/t", "--threads", "0"], "argument --threads"),
    ("train --att-weight nan", ["train", "--data", "{data}", "--out", "{W}/t", "--att-weight", "nan"],
     "argument --att-weight"),
    ("train --standstill-keep 2", ["train", "--data", "{data}", "--out", "{W}/t", "--standstill-keep", "2"],
     "argument --standstill-keep"),
    ("train --epochs 1e12", ["train", "--data", "{data}", "--out", "{W}/t", "--epochs", str(10**12)],
     "argument --epochs"),
    ("replay --fps 0", ["replay", "{run}", "--episode", "0:ClearNoon:0", "--fps", "0"], "argument --fps"),
    ("replay --scale 0", ["replay", "{run}", "--episode", "0:ClearNoon:0", "--scale", "0"], "argument --scale"),
    ("replay --scale inf", ["replay", "{run}", "--episode", "0:ClearNoon:0", "--scale", "inf"], "argument --scale"),
    ("evaluate --workers 10**6", ["evaluate", "--suite", "{suite}", "--workers", str(10**6)], "argument --workers"),
    ("evaluate --seeds past SUMO's int", ["evaluate", "--suite", "{suite}", "--seeds", str(2**40)], "--seeds"),
    ("render --warmup 1e9", ["render", "--out", "{W}/r", "--warmup", str(10**9)], "argument --warmup"),
    ("masks --step 0", ["masks", "{data}", "--frame", "x:0", "--out", "{W}/m.png", "--step", "0"],
     "argument --step"),
    ("pretrain --lr 0", ["pretrain", "--data", "{data}", "--out", "{W}/p", "--lr", "0"], "argument --lr"),
    ("pretrain --batch-size -3", ["pretrain", "--data", "{data}", "--out", "{W}/p", "--batch-size", "-3"],
     "argument --batch-size"),
    ("train-masks --width 0", ["train-masks", "--data", "{data}", "--out", "{W}/u", "--width", "0"],
     "argument --width"),
]  # fmt: skip


@pytest.mark.parametrize(("name", "argv", "words"), NUMBERS, ids=[c[0] for c in NUMBERS])
def test_numbers_are_bounded(name, argv, words, workspace, capsys):
    _refused(argv, words, workspace, capsys)


def test_plans_are_lazy_so_a_huge_request_allocates_nothing_up_front(tmp_path):
    from sumodrive.harness.data.collect import CollectConfig, ConditionPlanner, split_frames, validate_config

    config = CollectConfig(town="town01", density="empty", weathers=("ClearNoon",), hours=1e9, out=tmp_path)
    t0 = time.perf_counter()
    planner = ConditionPlanner(config, "ClearNoon")
    plans = planner.next_round()
    first = [next(plans) for _ in range(3)]
    assert time.perf_counter() - t0 < 1.0 and planner.pending == 15_000_000_000
    assert [p.index for p in first] == [0, 1, 2] and {p.max_frames for p in first} == {2400}
    for p in first:
        planner.done(p, p.max_frames)
    assert planner.pending == 15_000_000_000 - 3 and planner.total_frames == 3 * 2400
    small = ConditionPlanner(CollectConfig(town="town01", density="empty", weathers=("ClearNoon",), hours=0.1,
                                           out=tmp_path, max_episode_s=7.0), "ClearNoon")  # fmt: skip
    assert [p.max_frames for p in small.next_round()] == split_frames(3600, 70)
    for hours in (float("inf"), float("nan")):
        with pytest.raises(SumodriveError, match="--hours"):
            validate_config(CollectConfig(town="town01", density="empty", weathers=("ClearNoon",), hours=hours,
                                          out=tmp_path))  # fmt: skip


# ------------------------------------------------------------------ item 8: meaningful inputs

INPUTS = [
    ("evaluate --seeds 0,0", ["evaluate", "--suite", "{suite}", "--seeds", "0,0"], "twice"),
    ("evaluate --routes 0,0", ["evaluate", "--suite", "{suite}", "--routes", "0,0"], "twice"),
    ("evaluate --weathers A,A", ["evaluate", "--suite", "{suite}", "--weathers", "ClearNoon,WetNoon,ClearNoon"],
     "names ClearNoon twice"),
    ("collect --weathers A,A", ["collect", "--out", "{W}/new", "--hours", "0.001", "--weathers",
                                "WetNoon,WetNoon"], "names WetNoon twice"),
    ("train --weathers A,A", ["train", "--data", "{data}", "--out", "{W}/t", "--weathers", "ClearNoon,ClearNoon"],
     "names ClearNoon twice"),
    ("pretrain --towns A,A", ["pretrain", "--data", "{data}", "--out", "{W}/p", "--towns", "town01,town01"],
     "names town01 twice"),
    ("suite lists a weather twice", ["evaluate", "--suite", "{W}/bad/weather_twice.yaml", "--agent", "brake"],
     "field 'weathers': lists 'ClearNoon' twice"),
    ("suite lists a seed twice", ["evaluate", "--suite", "{W}/bad/seed_twice.yaml", "--agent", "brake"],
     "field 'seeds': lists 0 twice"),
    ("suite gives a key twice", ["evaluate", "--suite", "{W}/bad/key_twice.yaml", "--agent", "brake"],
     "key 'town' is given twice"),
    ("suite route starts at its goal", ["evaluate", "--suite", "{W}/bad/start_is_goal.yaml", "--agent", "brake"],
     "routes[0]': start equals goal"),
    ("suite route's goal behind its start", ["evaluate", "--suite", "{W}/bad/goal_behind_start.yaml", "--agent",
                                             "brake"], "goal_behind_start.yaml: route 0 goes nowhere"),
]  # fmt: skip


@pytest.mark.parametrize(("name", "argv", "words"), INPUTS, ids=[c[0] for c in INPUTS])
def test_inputs_must_mean_something(name, argv, words, workspace, capsys):
    _refused(argv, words, workspace, capsys)


WEATHER_VALUES = [
    ("cloudiness", 1.5, "less than or equal to 1"), ("rain_intensity", -0.1, "greater than or equal to 0"),
    ("wetness", 2, "less than or equal to 1"), ("ambient", 1.2, "less than or equal to 1"),
    ("fog_density", -0.001, "greater than or equal to 0"), ("sun_intensity", -1.0, "greater than or equal to 0"),
    ("sun_elevation_deg", 95.0, "less than or equal to 90"), ("sun_azimuth_deg", 361.0, "less than or equal to 360"),
    ("sun_azimuth_deg", -5.0, "greater than or equal to 0"), ("sky_zenith", [0, 300, 0], "less than or equal to 255"),
    ("fog_color", [0, 0, -1], "greater than or equal to 0"),
]  # fmt: skip


@pytest.mark.parametrize(("field", "value", "words"), WEATHER_VALUES, ids=[f"{f}={v}" for f, v, _ in WEATHER_VALUES])
def test_weather_values_are_checked_against_their_documented_ranges(field, value, words, tmp_path):
    from sumodrive.harness.core.config import load_weathers
    from sumodrive.sumo_scenarios import WEATHERS_FILE

    raw = yaml.safe_load(WEATHERS_FILE.read_text())
    raw["ClearNoon"][field] = value
    path = tmp_path / "weathers.yaml"
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(SumodriveError) as info:
        load_weathers(path)
    assert f"weather 'ClearNoon': field '{field}" in str(info.value) and words in str(info.value)
    assert len(load_weathers()) == len(raw)  # the shipped file is in range


def test_a_weather_given_twice_is_refused(tmp_path):
    from sumodrive.harness.core.config import load_weathers
    from sumodrive.sumo_scenarios import WEATHERS_FILE

    path = tmp_path / "weathers.yaml"
    text = WEATHERS_FILE.read_text()
    path.write_text(text + text[text.index("ClearNoon:"):text.index("ClearSunset:")])
    with pytest.raises(SumodriveError, match="key 'ClearNoon' is given twice"):
        load_weathers(path)
