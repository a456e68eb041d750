"""Files for people: every file and folder sumodrive writes has the mode ``open()`` and ``mkdir``
would give under the process's umask (``0o666`` / ``0o777`` less it), not ``mkstemp``'s ``0o600``."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from sumodrive.harness.core import atomic
from sumodrive.harness.core.atomic import atomic_write_bytes, atomic_write_text, current_umask

ROOT = Path(__file__).resolve().parents[3]


def modes(top: Path) -> dict[str, int]:
    """Permission bits of ``top`` and everything under it, by path relative to ``top.parent``."""
    out = {top.name: stat.S_IMODE(top.stat().st_mode)}
    for p in sorted(top.rglob("*")):
        out[str(p.relative_to(top.parent))] = stat.S_IMODE(p.lstat().st_mode)
    return out


def sumodrive(umask: int, *args: str) -> None:
    """``python -m sumodrive ARGS`` in a child whose umask is ``umask``."""
    r = subprocess.run([sys.executable, "-m", "sumodrive", *args], capture_output=True, text=True, cwd=ROOT,
                       preexec_fn=lambda: os.umask(umask), timeout=300)  # fmt: skip
    assert r.returncode == 0, r.stderr[-2000:]


@pytest.mark.parametrize("umask", [0o022, 0o077])
def test_a_run_its_rescore_and_its_report_are_written_with_the_umasks_modes(umask, tmp_path):
    """A real quickstart run of the brake agent (SUMO, two routes), rescored and reported: every
    file is 0o666 & ~umask (-rw-r--r-- under 022, -rw------- under 077), every folder 0o777 & ~umask."""
    run, report = tmp_path / "out" / "run", tmp_path / "out" / "report"
    sumodrive(umask, "evaluate", "--agent", "brake", "--workers", "0", "--out", str(run))
    sumodrive(umask, "rescore", str(run), "--scoring", "lb2")
    sumodrive(umask, "report", str(run), "--out", str(report), "--no-progress")
    found = modes(tmp_path / "out")
    files = {p: m for p, m in found.items() if (tmp_path / p).is_file()}
    folders = {p: m for p, m in found.items() if (tmp_path / p).is_dir()}
    # what was written: the tables, the journal, the step logs, the Leaderboard files, the page
    for name in ("run/manifest.json", "run/episodes.csv", "run/episodes/0_ClearNoon_0.json",
                 "run/steps/1_ClearNoon_0.csv.gz", "run/simulation_results_lb2.json", "report/index.html"):  # fmt: skip
        assert f"out/{name}" in files, sorted(files)
    assert {"out", "out/run", "out/run/episodes", "out/run/steps", "out/report"} <= set(folders)
    assert files == dict.fromkeys(files, 0o666 & ~umask), files
    assert folders == dict.fromkeys(folders, 0o777 & ~umask), folders


def test_the_umask_is_read_without_changing_it_and_each_write_follows_it(tmp_path):
    """``/proc/self/status`` gives the umask (no set-and-restore race); a umask the process sets
    later is honoured by the next write, as ``open()`` honours it; replacing a file gives it the
    new mode too."""
    assert atomic._proc_umask() is not None  # Linux: the thread-safe way is the one taken
    before = os.umask(0o027)
    try:
        assert current_umask() == 0o027 and os.umask(0o027) == 0o027  # reading it left it as it was
        atomic_write_text(tmp_path / "a.txt", "x")
        assert stat.S_IMODE((tmp_path / "a.txt").stat().st_mode) == 0o640
        with open(tmp_path / "b.txt", "w") as f:  # what open() gives, for comparison
            f.write("x")
        assert stat.S_IMODE((tmp_path / "b.txt").stat().st_mode) == 0o640
        os.umask(0o002)
        atomic_write_bytes(tmp_path / "a.txt", b"y")
        atomic_write_bytes(tmp_path / "sub" / "c.bin", b"z")  # and the folder it makes
        assert stat.S_IMODE((tmp_path / "a.txt").stat().st_mode) == 0o664
        assert stat.S_IMODE((tmp_path / "sub").stat().st_mode) == 0o775
        assert (tmp_path / "a.txt").read_bytes() == b"y"
        assert sorted(p.name for p in tmp_path.rglob("*")) == ["a.txt", "b.txt", "c.bin", "sub"]  # no temporary left
    finally:
        os.umask(before)
