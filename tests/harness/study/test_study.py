"""``sumodrive study`` on a real tiny grid (``tiny_study.yaml``: two cells, cilpp and att-loss, on
real SUMO, the real renderer and a real tiny training): end to end through the command, the rows
and where they come from, a re-run of the finished study that changes no file, ``kill -9`` inside
a training and between cells resumed to the same bytes of ``study.csv``, the ledger (a finished
study and one killed inside a training, each going on on "another machine" from its study folder
alone, to the same bytes; a round collected again that is not the recorded one refused), the cells
on Ray, a cell whose settings changed refused in one line, and bad specs refused in one line with
nothing written."""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch
import yaml
from PIL import Image

from sumodrive.harness.cli import main
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.study import load_spec
from sumodrive.harness.study.run import expert_share
from sumodrive.harness.study.spec import settings_sha256
from sumodrive.harness.study.table import COLUMNS
from sumodrive.model.checkpoint import read_checkpoint
from sumodrive.model.dataset import EpisodeRef
from tests.harness.procs import kill_group, left_behind, process_group

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[2]
SPEC, SUITE = "tiny_study.yaml", "tiny_suite.yaml"
CILPP, ATT = "cilpp_0.002h_expert_tiny_s0", "att-loss-lam10_0.002h_expert_tiny_s0"
OUTPUTS = ("study.csv", "summary.csv", "claims.csv", "claims.md")  # the tables a study writes


def workspace(folder: Path) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for name in (SPEC, SUITE):
        shutil.copy(HERE / name, folder / name)
    return folder


def command(*extra: str) -> list[str]:
    return [sys.executable, "-m", "sumodrive", "study", SPEC, "--no-progress", *extra]


def study(folder: Path, *extra: str, timeout: float = 600) -> subprocess.CompletedProcess:
    """The command in a subprocess, in ``folder`` (the spec's relative paths start there)."""
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.run(command(*extra), cwd=folder, env=env, capture_output=True, text=True, timeout=timeout)


def snapshot(folder: Path) -> dict[str, tuple]:
    """Every file and link under ``folder``: its bytes' sha256 (a link: its target) and mtime."""
    out = {}
    for p in sorted(folder.rglob("*")):
        if p.is_symlink():
            out[str(p.relative_to(folder))] = ("link", os.readlink(p), p.lstat().st_mtime_ns)
        elif p.is_file():
            out[str(p.relative_to(folder))] = (hashlib.sha256(p.read_bytes()).hexdigest(), p.stat().st_mtime_ns)
        else:
            out[str(p.relative_to(folder))] = ("dir",)
    return out

def assert_refused_in_one_line(w, capsys, words: str, label: str = "") -> None:
    """``study`` (and ``study --plan``) in workspace ``w``: exit 2, one ``error:`` line holding
    ``words``, no traceback, and nothing in ``w`` changed."""
    before = snapshot(w)
    for extra in ([], ["--plan"]):
        assert main(["study", SPEC, "--no-progress", *extra]) == 2
        err = capsys.readouterr().err
        lines = [ln for ln in err.splitlines() if ln.startswith("error:")]
        assert len(lines) == 1 and words in lines[0] and "Traceback" not in err, (label, err)
        assert snapshot(w) == before


def sha(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def record_of(cell: Path) -> dict:
    return json.loads((cell / "cell.json").read_text())


def manifest_identity(data: Path) -> str:
    """A dataset's identity: its manifest less the commits that collected it, in canonical JSON."""
    manifest = json.loads((data / "manifest.json").read_text())
    rest = {k: v for k, v in manifest.items() if k != "code_versions"}
    return hashlib.sha256(json.dumps(rest, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


@pytest.fixture(scope="module")
def grid(tmp_path_factory) -> tuple[Path, subprocess.CompletedProcess, float]:
    """The tiny grid, run once to the end by the command (each cell in a process of its own)."""
    w = workspace(tmp_path_factory.mktemp("grid"))
    t0 = time.monotonic()
    res = study(w)
    return w, res, time.monotonic() - t0


def test_the_tiny_grid_runs_end_to_end(grid):
    w, res, seconds = grid
    assert res.returncode == 0, res.stderr[-3000:]
    assert "Traceback" not in res.stderr and "error:" not in res.stderr
    assert "2 cells (2 run now, 0 done before)" in res.stdout and seconds < 600
    table = pd.read_csv(w / "study" / "study.csv", keep_default_na=False)
    assert tuple(table.columns) == COLUMNS
    assert table["cell"].tolist() == [CILPP, ATT] and table["method"].tolist() == ["cilpp", "att-loss"]
    assert table["att_weight"].astype(str).tolist() == ["", "10.0"] and (table["hours"] == 0.002).all()
    assert (table["train_seed"] == 0).all() and (table["eval_seed"] == 0).all() and (table["episodes"] == 1).all()
    assert (table["suite"] == "tiny").all() and (table["suite_name"] == "tiny_suite").all()
    for row in table.to_dict("records"):
        cell = w / "cells" / row["cell"]
        # the figures are the evaluation's own, per seed over its weathers
        per_seed = pd.read_csv(cell / "eval" / "tiny" / "per_seed.csv")
        mine = per_seed[(per_seed["weather"] == "all") & (per_seed["seed"] == 0)].iloc[0]
        assert [row[m] for m in ("SR", "DS", "RC", "IS")] == pytest.approx([mine.sr, mine.ds, mine.rc, mine["is"]])
        # the checkpoint it came from: the last training's, the one the evaluation ran
        assert row["checkpoint"] == f"cells/{row['cell']}/train-1/best.pt"
        assert row["checkpoint_sha256"] == sha(w / row["checkpoint"])
        assert json.loads((cell / "eval" / "tiny" / "manifest.json").read_text())["agent"]["sha256"] == \
            row["checkpoint_sha256"]  # fmt: skip
        meta = read_checkpoint(w / row["checkpoint"]).meta
        # the data: the cell's own dataset, as its last training read it (expert hours and its round)
        assert row["data"] == f"cells/{row['cell']}/data" and row["expert_data"] == "expert"
        assert row["data_sha256"] == meta["dataset_sha256"] == manifest_identity(cell / "data")
        assert meta["rounds_used"] == {"0": 72, "1": 36} and row["expert_hours"] == 0.002
        assert row["round_hours"] == pytest.approx(0.001)
        assert meta["method"] == row["method"] and meta["seed"] == 0
        # the recipe: the pretrained backbone under both trainings
        backbone = sha(cell / "pretrain" / "backbone.pt")
        assert meta["backbone_weights_sha256"] == backbone
        first = read_checkpoint(cell / "train-0" / "best.pt").meta
        assert first["backbone_weights_sha256"] == backbone and first["rounds_used"] == {"0": 72}
        assert pd.read_csv(cell / "train-0" / "metrics.csv")["epoch"].tolist() == list(range(6))
        # the cell's identity
        record = json.loads((cell / "cell.json").read_text())
        assert record["settings_sha256"] == row["cell_sha256"] == settings_sha256(record["settings"])
        assert record["settings"]["recipe"]["name"] == row["recipe"] == "tiny"
        assert record["settings"]["recipe"]["preset"]["model"]["image_size"] == [48, 48]
        # the study's folder holds a copy of the checkpoint (what gets committed; the cells are not)
        assert sha(w / "study" / "checkpoints" / f"{row['cell']}.pt") == row["checkpoint_sha256"]
    assert sorted(p.name for p in (w / "study" / "checkpoints").iterdir()) == sorted(f"{c}.pt" for c in (CILPP, ATT))
    # the ledger: what each cell finished, in the study's folder (committed; the cells are not)
    for cell in (CILPP, ATT):
        here, kept = w / "cells" / cell, w / "study" / "ledger" / cell
        assert (kept / "cell.json").read_bytes() == (here / "cell.json").read_bytes()
        steps = ["data", "pretrain", "train-0", "round-1", "train-1", "eval-tiny"]
        assert sorted(p.stem for p in (kept / "steps").iterdir()) == sorted(steps)
        for step in steps:
            mine, theirs = (json.loads((f / "steps" / f"{step}.json").read_text()) for f in (here, kept))
            assert mine == theirs, step
        for k in (0, 1):  # each training's kept checkpoint and its metrics; its state in progress gone
            marker = json.loads((kept / "steps" / f"train-{k}.json").read_text())
            assert sha(kept / f"train-{k}" / "best.pt") == marker["sha256"] == sha(here / f"train-{k}" / "best.pt")
            assert sorted(p.name for p in (kept / f"train-{k}").iterdir()) == ["best.pt", "metrics.csv"]
        assert sha(kept / "pretrain" / "backbone.pt") == sha(here / "pretrain" / "backbone.pt")
        for name in ("episodes.csv", "per_seed.csv", "manifest.json"):
            assert (kept / "eval" / "tiny" / name).read_bytes() == (here / "eval" / "tiny" / name).read_bytes()
        # the content of what was collected: each episode's name and frames
        data = json.loads((kept / "steps" / "data.json").read_text())
        own = sorted(p.name for p in (here / "data" / "episodes").iterdir() if "_r1_" in p.name)
        rnd = json.loads((kept / "steps" / "round-1.json").read_text())
        for marker, names in ((data, record_of(here)["expert_episodes"]), (rnd, own)):
            lines = "".join(f"{n} {sha(here / 'data' / 'episodes' / n / 'frames.csv')}\n" for n in sorted(names))
            assert marker["content_sha256"] == hashlib.sha256(lines.encode()).hexdigest()
    # the summary: per evaluation and method, the mean over training seeds (one here: no std)
    summ = pd.read_csv(w / "study" / "summary.csv", keep_default_na=False)
    assert summ["method"].tolist() == ["cilpp", "att-loss"] and (summ["seeds"] == 1).all()
    for m in ("SR", "DS", "RC", "IS"):
        assert summ[f"{m}_mean"].tolist() == pytest.approx(table[m].tolist()) and (summ[f"{m}_std"] == "").all()
    # against the paper: the gains this grid can test (one size, one run each), none at its condition
    claims = pd.read_csv(w / "study" / "claims.csv", keep_default_na=False)
    assert claims["kind"].tolist() == ["gain"] * 3 and claims["metric"].tolist() == ["SR", "DS", "RC"]
    assert (claims["suite"] == "tiny").all() and not claims["paper_condition"].any()
    by_method = table.set_index("method")
    for c in claims.to_dict("records"):
        assert c["a_mean"] == pytest.approx(by_method.loc["att-loss", c["metric"]])
        assert c["b_mean"] == pytest.approx(by_method.loc["cilpp", c["metric"]])
        assert c["verdict"] == "unclear (one training run: direction only)" and c["paper"] == ""
    md = (w / "study" / "claims.md").read_text()
    assert md.startswith("# tiny_study.yaml: against the paper") and "No cell has finished an evaluation" in md
    assert md.count("unclear (one training run") == 3


def test_each_cell_has_its_own_data_drawn_from_the_one_expert_collection(grid):
    w = grid[0]
    expert = w / "expert" / "episodes"
    assert len(list(expert.iterdir())) == 3  # 0.003 h in episodes of 36 frames
    shares, rounds = {}, {}
    for cell in (CILPP, ATT):
        episodes = w / "cells" / cell / "data" / "episodes"
        links = sorted(p.name for p in episodes.iterdir() if p.is_symlink())
        # the expert hours: links to the shared collection's episodes, 0.002 h of its 0.003 h
        assert len(links) == 2 and all((episodes / n).resolve() == (expert / n).resolve() for n in links)
        assert all(not Path(os.readlink(episodes / n)).is_absolute() for n in links)
        shares[cell] = links
        own = sorted(p for p in episodes.iterdir() if not p.is_symlink())
        assert own and all("_r1_" in p.name for p in own)
        rounds[cell] = {p.name: sha(p / "frames.csv") for p in own}
        # its round was driven by its own first checkpoint
        driver = json.loads((own[0] / "episode.json").read_text())["driver"]
        assert driver["sha256"] == sha(w / "cells" / cell / "train-0" / "best.pt") and driver["beta"] == 0.5
        # the shared episodes' caches stay with the collection; the cell's cache holds its round only
        cached = {p.name for p in (w / "cells" / cell / "data" / "cache").glob("*/*")}
        assert cached and all("_r1_" in n for n in cached)
    assert shares[CILPP] == shares[ATT]  # the same hours for both methods
    assert rounds[CILPP].keys() == rounds[ATT].keys() and rounds[CILPP] != rounds[ATT]  # but each its own rounds
    assert {p.name for p in (w / "expert" / "cache").glob("48x48_3x3/*")} >= set(shares[CILPP])
    manifest = json.loads((w / "expert" / "manifest.json").read_text())
    assert manifest["frames"] == 108 and manifest["by_round"].keys() == {"0"}


def test_the_figures_are_written(grid):
    w = grid[0]
    for name, at_least in (("metrics_vs_hours.png", (300, 600)), ("attention.png", (600, 700))):
        with Image.open(w / "study" / name) as img:
            assert img.format == "PNG" and img.size[0] >= at_least[0] and img.size[1] >= at_least[1], name
            pixels = np.asarray(img.convert("RGB"))
        assert pixels.std() > 10, name  # drawn, not blank
    # the attention figure: both methods and the target, on the same frame, three cameras each
    with Image.open(w / "study" / "attention.png") as img:
        assert img.size == (150 + 3 * 256 + 4 * 6, 40 + 3 * (256 + 6) + 6)


def test_a_finished_study_run_again_changes_nothing(grid):
    w = grid[0]
    before = snapshot(w)
    res = study(w)
    assert res.returncode == 0, res.stderr[-3000:]
    assert "2 cells (0 run now, 2 done before)" in res.stdout and "wrote nothing" in res.stdout
    assert snapshot(w) == before
    plan = study(w, "--plan")
    assert plan.returncode == 0 and plan.stdout.count(" done") == 2 and snapshot(w) == before


def _wait(proc: subprocess.Popen, ready, timeout: float = 600) -> None:
    end = time.monotonic() + timeout
    while not ready():
        assert proc.poll() is None, f"the study ended first ({proc.returncode}): {proc.stderr.read()[-3000:]}"
        assert time.monotonic() < end, "timed out"
        time.sleep(0.005)


def _kill(proc: subprocess.Popen) -> str:
    os.killpg(proc.pid, signal.SIGKILL)
    _, err = proc.communicate()
    assert not left_behind(proc.pid), f"left behind: {process_group(proc.pid)}"
    return err


def test_kill_9_inside_a_training_and_between_cells_resumes_with_the_same_rows(grid, tmp_path):
    w = workspace(tmp_path / "w")
    first = w / "cells" / CILPP
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    popen = dict(cwd=w, env=env, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    proc = subprocess.Popen(command(), **popen)
    try:
        # kill -9 inside the first cell's first training, once its first epoch is in last.pt (and the ledger's)
        _wait(proc, lambda: (w / "study" / "ledger" / CILPP / "train-0" / "last.pt").exists())
        _kill(proc)
        assert read_checkpoint(first / "train-0" / "last.pt").meta["epoch"] < 5  # killed inside it
        assert not (first / "steps" / "train-0.json").exists()
        plan = study(w, "--plan")
        states = {ln.split()[0]: " ".join(ln.split()[1:]) for ln in plan.stdout.splitlines()[2:]}
        epochs = read_checkpoint(first / "train-0" / "last.pt").meta["epoch"] + 1
        assert plan.returncode == 0
        assert states == {CILPP: f"2/6 steps, next train-0 ({epochs}/6 epochs done)", ATT: "not started"}
        # this machine's study folder as git would hold it now, for another machine (below)
        ledger_epoch = read_checkpoint(w / "study" / "ledger" / CILPP / "train-0" / "last.pt").meta["epoch"]
        assert not (w / "study" / "ledger" / CILPP / "steps" / "train-0.json").exists()
        other = elsewhere(w, tmp_path / "other")
        # again, and kill -9 between the cells: the first one done (its rows and figures written as it
        # landed), the second not
        assert not list((w / "study").glob("*.png"))
        proc = subprocess.Popen(command(), **popen)
        _wait(proc, lambda: (w / "study" / "attention.png").exists())
        err = _kill(proc)
        assert f"resuming cells/{CILPP}/train-0 after epoch" in err
        assert (first / "steps" / "eval-tiny.json").exists()
        assert not (w / "cells" / ATT / "steps" / "eval-tiny.json").exists()
        assert pd.read_csv(w / "study" / "study.csv")["cell"].tolist() == [CILPP]
        assert (w / "study" / "metrics_vs_hours.png").is_file()
        done = snapshot(first)
        proc = subprocess.Popen(command(), **popen)
        out, err = proc.communicate(timeout=600)
    finally:
        kill_group(proc.pid)
    assert proc.returncode == 0, err[-3000:]
    assert "2 cells (1 run now, 1 done before)" in out
    assert snapshot(first) == done  # the finished cell is not touched again
    # the same rows, to the byte (checkpoints' sha256 included), as the uninterrupted grid's
    for name in (*OUTPUTS, f"checkpoints/{CILPP}.pt", f"checkpoints/{ATT}.pt"):
        assert (w / "study" / name).read_bytes() == (grid[0] / "study" / name).read_bytes(), name
    assert pd.read_csv(first / "train-0" / "metrics.csv")["epoch"].tolist() == list(range(6))
    # on another machine, with only the study's folder as it was at the first kill: the data made
    # again, the pretraining restored, the training resumed after the ledger's last epoch, the same bytes
    plan = study(other, "--plan")
    assert plan.returncode == 0 and f"{CILPP} 0/6 steps (2 more in the ledger), next train-0 " \
        f"({ledger_epoch + 1}/6 epochs done)" in " ".join(plan.stdout.split()), plan.stdout  # fmt: skip
    res = study(other)
    assert res.returncode == 0, res.stderr[-3000:]
    assert f"train-0: resuming from the ledger's study/ledger/{CILPP}/train-0/last.pt" in res.stderr
    assert f"resuming cells/{CILPP}/train-0 after epoch {ledger_epoch}" in res.stderr
    assert "2 cells (2 run now, 1 restored from its ledger, 0 done before)" in res.stdout
    for name in (*OUTPUTS, f"checkpoints/{CILPP}.pt", f"checkpoints/{ATT}.pt"):
        assert (other / "study" / name).read_bytes() == (grid[0] / "study" / name).read_bytes(), name
    assert pd.read_csv(other / "cells" / CILPP / "train-0" / "metrics.csv")["epoch"].tolist() == list(range(6))


def elsewhere(source: Path, w: Path) -> Path:
    """Workspace ``w`` on "another machine": the specs and the study's folder of ``source`` (what git
    holds), without its cells or its expert collection."""
    workspace(w)
    shutil.copytree(source / "study", w / "study")
    return w


def _same_rows_as(w: Path, grid_dir: Path) -> None:
    for name in (*OUTPUTS, f"checkpoints/{CILPP}.pt", f"checkpoints/{ATT}.pt"):
        assert (w / "study" / name).read_bytes() == (grid_dir / "study" / name).read_bytes(), name


def test_a_finished_study_on_another_machine_is_restored_from_its_ledger(grid, tmp_path):
    w = elsewhere(grid[0], tmp_path / "w")
    ledger = snapshot(w / "study" / "ledger")
    res = study(w)
    assert res.returncode == 0, res.stderr[-3000:]
    assert "2 cells (0 run now, 2 restored from its ledger, 0 done before)" in res.stdout
    _same_rows_as(w, grid[0])
    assert snapshot(w / "study" / "ledger") == ledger  # the ledger is read, not written
    for cell in (CILPP, ATT):
        here = w / "cells" / cell
        # nothing trained or evaluated again, and no data made again (no training reads it)
        assert not list(here.glob("train-*/last.pt")) and not list(here.glob("eval/tiny/episodes/*"))
        assert not (here / "data").exists()
        assert (here / "eval" / "tiny" / "episodes.csv").read_bytes() == \
            (grid[0] / "cells" / cell / "eval" / "tiny" / "episodes.csv").read_bytes()  # fmt: skip
    again = study(w)
    assert again.returncode == 0 and "2 cells (0 run now, 2 done before)" in again.stdout


def test_a_round_collected_again_from_the_ledger_must_be_the_recorded_one(grid, tmp_path):
    w = elsewhere(grid[0], tmp_path / "w")
    kept = w / "study" / "ledger" / CILPP
    for name in ("train-1", "eval-tiny"):  # the last training and its evaluation are still to run
        (kept / "steps" / f"{name}.json").unlink()
    shutil.rmtree(kept / "train-1")
    shutil.rmtree(kept / "eval")
    marker = json.loads((kept / "steps" / "round-1.json").read_text())
    wrong = {**marker, "content_sha256": "0" * 64}
    (kept / "steps" / "round-1.json").write_text(json.dumps(wrong))
    res = study(w)
    lines = [ln for ln in res.stderr.splitlines() if ln.startswith("error:")]
    assert res.returncode == 2 and "Traceback" not in res.stderr, res.stderr[-3000:]
    assert len(lines) == 1 and f"cell {CILPP}: round-1 collected again does not give the episodes its ledger" \
        in lines[0] and "recorded 000000000000" in lines[0], lines  # fmt: skip
    assert not (w / "cells" / CILPP / "steps" / "round-1.json").exists()
    # the recorded content: collected again (driven by the restored train-0), it is the same
    (kept / "steps" / "round-1.json").write_text(json.dumps(marker))
    res = study(w)
    assert res.returncode == 0, res.stderr[-3000:]
    assert "2 cells (1 run now, 2 restored from its ledger, 0 done before)" in res.stdout
    _same_rows_as(w, grid[0])  # the last training again, on the same data: the same checkpoint
    assert json.loads((kept / "steps" / "train-1.json").read_text())["sha256"] == \
        sha(grid[0] / "cells" / CILPP / "train-1" / "best.pt")  # fmt: skip


def test_the_cells_on_ray_give_the_same_rows(grid, tmp_path):
    pytest.importorskip("ray")
    w = workspace(tmp_path / "w")
    _edit(w / SPEC, lambda r: r["resources"].update(keep_caches=False, keep_round_images=False))  # not identity
    res = study(w, "--backend", "ray", "--workers", "2")
    assert res.returncode == 0, res.stderr[-3000:]
    for name in OUTPUTS:
        assert (w / "study" / name).read_bytes() == (grid[0] / "study" / name).read_bytes(), name
    # the cells' own caches went once their last training was done; the shared ones stay
    assert not list((w / "cells").glob("*/data/cache")) and list((w / "expert" / "cache").glob("*/*"))
    # and so did the images of their own rounds, each episode's record kept; the expert's are all there
    for cell in (CILPP, ATT):
        own = [e for e in (w / "cells" / cell / "data" / "episodes").iterdir() if not e.is_symlink()]
        assert own and all((e / "frames.csv").is_file() and (e / "episode.json").is_file() for e in own)
        assert not [p for e in own for p in e.glob("*.png")]

    def images(expert: Path) -> dict[str, int]:
        return {e.name: len(list(e.glob("*.png"))) for e in (expert / "episodes").iterdir()}

    assert images(w / "expert") == images(grid[0] / "expert") and min(images(w / "expert").values()) > 0


def test_a_rounds_images_go_once_a_training_has_cached_them(tmp_path):
    """``keep_round_images: false``: after the training that follows a round (it built the round's
    caches, which the later trainings read), the round's images go; the next round's stay until a
    training has cached them too."""
    w = workspace(tmp_path / "w")

    def two_rounds(r):
        r["resources"].update(keep_round_images=False)
        r["recipes"]["tiny"]["rounds"] = [{"hours": 0.001, "beta": 0.5, "epochs": 2},
                                          {"hours": 0.001, "beta": 0.5, "epochs": 2}]  # fmt: skip
        r["grid"]["method"] = ["cilpp"]

    _edit(w / SPEC, two_rounds)
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    proc = subprocess.Popen(command(), cwd=w, env=env, start_new_session=True, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)  # fmt: skip
    cell = w / "cells" / CILPP
    try:
        _wait(proc, lambda: (cell / "steps" / "round-2.json").exists())  # train-2, the last, still to come
        _kill(proc)
    finally:
        kill_group(proc.pid)
    own = {k: [e for e in (cell / "data" / "episodes").iterdir() if f"_r{k}_" in e.name] for k in (1, 2)}
    assert own[1] and own[2]
    assert all((e / "frames.csv").is_file() and not list(e.glob("*.png")) for e in own[1])  # cached by train-1
    assert all(list(e.glob("*.png")) for e in own[2])  # not cached yet
    cached = {p.name for p in (cell / "data" / "cache").glob("*/*")}
    assert {e.name for e in own[1]} <= cached and not {e.name for e in own[2]} & cached
    res = study(w)  # train-2 reads round 1 from its caches, and caches round 2
    assert res.returncode == 0, res.stderr[-3000:]
    assert not [p for k in (1, 2) for e in own[k] for p in e.glob("*.png")]
    assert read_checkpoint(cell / "train-2" / "best.pt").meta["rounds_used"].keys() == {"0", "1", "2"}


def test_a_checkpoint_changed_since_its_step_is_one_line_from_the_cells_process(grid, tmp_path):
    w = tmp_path / "w"
    shutil.copytree(grid[0], w, symlinks=True)
    cell = w / "cells" / CILPP
    shutil.copy(cell / "train-0" / "best.pt", cell / "train-1" / "best.pt")  # not what train-1 made
    (cell / "steps" / "eval-tiny.json").unlink()  # so that the cell runs again, in a process of its own
    before = snapshot(w)
    res = study(w)
    lines = [ln for ln in res.stderr.splitlines() if ln.startswith("error:")]
    assert res.returncode == 2 and "Traceback" not in res.stderr, res.stderr[-3000:]
    assert len(lines) == 1 and f"cell {CILPP}: cells/{CILPP}/train-1/best.pt is missing or changed since train-1 " \
        "recorded it" in lines[0]  # fmt: skip
    assert snapshot(w) == before


def test_a_full_disk_in_a_cell_is_one_line_and_keeps_what_was_written(grid, tmp_path, monkeypatch, capsys):
    import errno

    from sumodrive.harness.core import atomic

    def full(path, mode="wb"):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        yield  # pragma: no cover

    w = tmp_path / "w"
    shutil.copytree(grid[0], w, symlinks=True)
    for folder in (w / "cells" / ATT, w / "study" / "ledger" / ATT):  # its evaluation runs again: its manifest's write
        (folder / "steps" / "eval-tiny.json").unlink()
    monkeypatch.chdir(w)
    before = snapshot(w)
    monkeypatch.setattr(atomic, "atomic_file", contextlib.contextmanager(full))
    assert main(["study", SPEC, "--no-progress", "--workers", "0"]) == 2
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and "Traceback" not in err, err
    assert f"cell {ATT}: cells/{ATT}/eval/tiny/manifest.json: No space left on device; free disk space" in lines[0]
    assert snapshot(w) == before and not list(w.rglob("*.tmp"))


def test_a_cell_of_another_expert_share_is_refused(grid, monkeypatch):
    from sumodrive.harness.study.cell import CellJob, EvalJob, check_record

    w = grid[0]
    monkeypatch.chdir(w)
    s = load_spec(SPEC)
    cell = next(c for c in s.cells if c.id == CILPP)
    record = json.loads((w / "cells" / CILPP / "cell.json").read_text())
    evals = tuple(EvalJob(ev, (0,), s.scoring) for ev in s.evaluations)

    def job(episodes):
        return CellJob(cell, Path("cells") / CILPP, s.expert, tuple(episodes), evals, s.resources)

    assert check_record(job(record["expert_episodes"]), SPEC) == record
    with pytest.raises(SumodriveError, match="made from other expert episodes .2 stored, 1 now"):
        check_record(job(record["expert_episodes"][:1]), SPEC)
    assert check_record(job([]), SPEC, episodes=False) == record


@pytest.mark.skipif(torch.cuda.is_available(), reason="this machine has the device")
def test_a_device_the_machine_lacks_is_one_line_before_any_work(tmp_path, monkeypatch, capsys):
    w = workspace(tmp_path / "w")
    _edit(w / SPEC, lambda r: r["resources"].update(device="cuda"))
    monkeypatch.chdir(w)
    before = snapshot(w)
    assert main(["study", SPEC, "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.count("error:") == 1 and "field 'resources.device': cuda: CUDA is not available" in err, err
    assert snapshot(w) == before


def _edit(spec: Path, change) -> None:
    raw = yaml.safe_load(spec.read_text())
    change(raw)
    spec.write_text(yaml.safe_dump(raw, sort_keys=False))


@pytest.mark.parametrize(("change", "words"), [
    (lambda r: r["recipes"]["tiny"].update(epochs=5), f"cell {CILPP} in cells was made with other settings "
                                                      "(recipe.epochs: stored 6, now 5)"),
    (lambda r: r["recipes"]["tiny"]["train"].update(lr=0.002), "recipe.preset.lr: stored 0.001, now 0.002"),
    (lambda r: r["expert"].update(subset_seed=3), "expert.subset_seed: stored 0, now 3"),
    (lambda r: r["evaluate"]["suites"][0].update(weathers=["WetNoon"]), "evaluation 'tiny' was made with other "
                                                                        "settings (weathers"),
])  # fmt: skip
def test_a_cell_made_with_other_settings_is_refused_in_one_line(grid, tmp_path, monkeypatch, capsys, change, words):
    w = tmp_path / "w"
    shutil.copytree(grid[0], w, symlinks=True)
    _edit(w / SPEC, change)
    monkeypatch.chdir(w)
    assert_refused_in_one_line(w, capsys, words)


def test_a_share_is_drawn_per_weather_and_a_larger_one_holds_a_smaller(tmp_path, monkeypatch):
    monkeypatch.chdir(workspace(tmp_path))
    spec = tmp_path / SPEC
    _edit(spec, lambda r: (r["expert"].update(weathers=["ClearNoon", "WetNoon"], hours=2.0),
                           r["grid"].update(hours=[0.5, 1.0, 2.0])))  # fmt: skip
    s = load_spec(spec)
    rng = np.random.default_rng(7)
    episodes = [EpisodeRef(f"town01_{w}_regular_s1_e{i}", "town01", w, "regular", 1, i, i, int(rng.integers(200, 2400)),
                           48, 20.0, 4, tmp_path) for w in ("ClearNoon", "WetNoon") for i in range(60)]  # fmt: skip
    by = {e.name: e for e in episodes}
    shares = {}
    for cell in s.cells:
        names = expert_share(s, cell, episodes)
        assert names == expert_share(s, cell, list(reversed(episodes)))  # deterministic, whatever the order
        for w in ("ClearNoon", "WetNoon"):
            frames = sum(by[n].frames for n in names if by[n].weather == w)
            assert cell.hours / 2 * 36000 <= frames < cell.hours / 2 * 36000 + 2400
        shares.setdefault(cell.hours, set()).add(names)
    assert all(len(v) == 1 for v in shares.values())  # the same share for both methods
    half, one, two = (next(iter(shares[h])) for h in (0.5, 1.0, 2.0))
    assert set(half) < set(one) < set(two)


def test_a_list_of_grids_is_the_union_of_their_cells_and_a_round_may_set_its_own_start(tmp_path, monkeypatch,
                                                                                        capsys):  # fmt: skip
    monkeypatch.chdir(workspace(tmp_path))
    spec = tmp_path / SPEC

    def two_grids(r):
        r["recipes"]["tiny"]["rounds"] = [{"hours": 0.001, "beta": 0.5, "warm_start": True},
                                          {"hours": 0.001, "beta": 0.5, "epochs": 3}]  # fmt: skip
        r["recipes"]["tiny"]["warm_start"] = False
        r["grid"] = [dict(r["grid"]), {**r["grid"], "method": ["att-loss"], "seed": [0, 1]}]

    _edit(spec, two_grids)
    s = load_spec(spec)
    assert [c.id for c in s.cells] == [CILPP, ATT, ATT.replace("_s0", "_s1")]  # the one cell both grids make, once
    rounds = s.cells[0].recipe.rounds
    assert [(r.epochs, r.warm_start) for r in rounds] == [(6, True), (3, False)]
    _edit(spec, lambda r: r["grid"][1].update(recipe=["nope"]))
    assert_refused_in_one_line(tmp_path, capsys, "field 'grid[1].recipe'")


BAD_SPECS = [
    ("unknown field", lambda r: r.update(colour="red"), "unknown field(s) colour"),
    ("a mask method", lambda r: r["grid"].update(method=["soft-mask"]), "field 'grid.method[0]'"),
    ("more hours than the expert's", lambda r: r["grid"].update(hours=[0.01]), "raise expert.hours"),
    ("no hours", lambda r: r["grid"].update(hours=[-1.0]), "field 'grid.hours[0]'"),
    ("hours twice", lambda r: r["grid"].update(hours=[0.001, 0.001]), "lists 0.001 twice"),
    ("seed twice", lambda r: r["grid"].update(seed=[0, 0]), "lists 0 twice"),
    ("unknown recipe", lambda r: r["grid"].update(recipe=["nope"]), "which recipes lacks"),
    ("unknown weather set", lambda r: r["grid"].update(weathers=["wet"]), "which weather_sets lacks"),
    ("a test weather in training", lambda r: r.update(weather_sets={"w": ["WetSunset"]}, grid={**r["grid"],
                                                                                          "weathers": ["w"]}),
     "WetSunset is a test weather"),
    ("a validation weather collected", lambda r: r["expert"].update(weathers=["CloudyNoon"]),
     "CloudyNoon is a validation weather"),
    ("a set outside the expert's weathers", lambda r: r.update(weather_sets={"w": ["WetNoon"]},
                                                               grid={**r["grid"], "weathers": ["w"]}),
     "WetNoon is not among expert.weathers"),
    ("unknown suite", lambda r: r["evaluate"]["suites"][0].update(suite="nope"), "valid suites"),
    ("route past the suite", lambda r: r["evaluate"]["suites"][0].update(routes=[3]), "has routes 0-0"),
    ("evaluation named twice", lambda r: r["evaluate"]["suites"].append(dict(r["evaluate"]["suites"][0])),
     "names 'tiny' twice"),
    ("milestones past the epochs", lambda r: r["recipes"]["tiny"]["train"].update(lr_milestones=[50]),
     "lr_milestones"),
    ("heads that do not divide the width", lambda r: r["recipes"]["tiny"]["model"].update(n_heads=5),
     "multiple of n_heads"),
    ("negative λ", lambda r: r["grid"].update(att_weight=[-1.0]), "field 'grid.att_weight[0]'"),
    ("unknown device", lambda r: r["resources"].update(device="tpu"), "field 'resources.device'"),
    ("cells in out", lambda r: r.update(cells="study"), "field 'cells'"),
    ("bad frame", lambda r: r.update(figures={"attention_frames": ["x"]}), "EPISODE:FRAME"),
    ("a bad name", lambda r: r["recipes"].update({"a b": r["recipes"]["tiny"]}), "it names folders"),
    ("no expert", lambda r: r.pop("expert"), "missing field 'expert'"),
]  # fmt: skip


@pytest.mark.parametrize(("what", "change", "words"), BAD_SPECS, ids=[b[0] for b in BAD_SPECS])
def test_a_bad_spec_is_one_line_and_writes_nothing(what, change, words, tmp_path, monkeypatch, capsys):
    w = workspace(tmp_path / "w")
    _edit(w / SPEC, change)
    monkeypatch.chdir(w)
    assert_refused_in_one_line(w, capsys, words, what)


@pytest.mark.parametrize(("spec", "flags", "words"), [
    ("{W}/missing.yaml", [], "file not found"),
    ("{W}", [], "is a folder"),
    ("{W}/tiny_suite.yaml", [], "field(s)"),
    ("{W}/dup.yaml", [], "given twice"),
    ("{W}/list.yaml", [], "expected a mapping"),
    ("{W}/spec.txt", [], "a YAML file"),
    ("{W}/tiny_study.yaml", ["--backend", "ray", "--workers", "0"], "--workers"),
    ("{W}/outfile.yaml", [], "is a file"),
    ("{W}/foreign.yaml", [], "holds nothing sumodrive wrote"),
])  # fmt: skip
def test_a_bad_spec_file_or_flag_is_one_line(spec, flags, words, tmp_path, monkeypatch, capsys):
    w = workspace(tmp_path / "w")
    text = (w / SPEC).read_text()
    (w / "dup.yaml").write_text(text + "out: again\n")
    (w / "list.yaml").write_text("- 1\n")
    (w / "spec.txt").write_text(text)
    (w / "outfile.yaml").write_text(text.replace("out: study", "out: afile"))
    (w / "afile").write_text("a user's file\n")
    (w / "foreign.yaml").write_text(text.replace("out: study", "out: kept"))
    (w / "kept").mkdir()
    (w / "kept" / "notes.txt").write_text("a user's notes\n")
    monkeypatch.chdir(w)
    before = snapshot(w)
    assert main(["study", spec.replace("{W}", str(w)), "--no-progress", *flags]) == 2
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and words in lines[0] and "Traceback" not in err, err
    assert snapshot(w) == before


def test_a_spec_in_its_own_out_folder_is_accepted(tmp_path, monkeypatch, capsys):
    """The real spec lies in the folder it writes (results/study/study.yaml): that one file is no
    obstacle to the folder being the study's; and the shipped spec of the paper's grid is valid."""
    w = workspace(tmp_path / "w")
    (w / "study").mkdir()
    shutil.move(w / SPEC, w / "study" / SPEC)
    _edit(w / "study" / SPEC, lambda r: r.update(out="study"))
    monkeypatch.chdir(w)
    from sumodrive.harness.core.folders import STUDY, check_out

    s = load_spec(Path("study") / SPEC)
    assert check_out(s.out, STUDY, keep=(SPEC,)) == Path("study")
    real = load_spec(REPO / "results" / "study" / "study.yaml")
    assert len(real.cells) == 10 and {c.method for c in real.cells} == {"cilpp", "att-loss"}
    assert sorted({c.hours for c in real.cells}) == [2.0, 4.0] and sorted({c.seed for c in real.cells}) == [0, 1, 2]
    pretrained = [c for c in real.cells if c.recipe.pretrain is not None]
    assert len(pretrained) == 8 and {(c.hours, c.seed) for c in real.cells if c.recipe.pretrain is None} == {(2, 0)}
    # the budget's cut (the spec's header): the 4 h cells' seeds 1 and 2; the 2 h cells keep all three
    assert {c.seed for c in real.cells if c.hours == 4.0} == {0}
    assert sorted(c.seed for c in pretrained if c.hours == 2.0) == [0, 0, 1, 1, 2, 2]
    # issue 25's recipe: five own rounds, warm-started 6 epochs after the first four, 12 afresh after the last
    rounds = real.cells[0].recipe.rounds
    assert [r.hours for r in rounds] == [1.0, 0.5, 1.0, 1.0, 1.0] and {r.beta for r in rounds} == {0.25}
    assert [(r.epochs, r.warm_start) for r in rounds] == [(6, True)] * 4 + [(12, False)]
    assert [e.suite for e in real.evaluations] == ["nocrash-town02-busy-newweather", "nocrash-town02-busy",
                                                   "nocrash-town01-busy-newweather"]  # fmt: skip
    assert real.evaluations[1].weathers == ("ClearNoon", "HardRainNoon") and real.eval_seeds is None
    assert all(c.recipe.preset.augment for c in real.cells)
