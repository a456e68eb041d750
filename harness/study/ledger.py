"""A study's ledger: what each cell has finished, kept in the study's own folder so that the study
goes on from it on another machine.

A cell's folder (``harness.study.cell``) lives under the study's ``cells`` folder: tens of GB of
data and caches, never committed, gone with the machine. Its ledger, ``<out>/ledger/<cell id>/``,
is small (a few MB per training) and lies beside ``study.csv``, where it is committed with it::

    cell.json                the cell's record (its settings, expert episodes and evaluations)
    steps/<step>.json        the marker of each finished step, as the step wrote it; a collected
                             step's (``data``, ``round-<k>``) names the content of the episodes it
                             made (``content_sha256``: their names and the sha256 of each
                             ``frames.csv``)
    pretrain/                backbone.pt and pretrain.json of the finished pretraining
    train-<k>/               the checkpoint the recipe keeps (best.pt or last.pt) and metrics.csv of
                             each finished training; of the training in progress, its last.pt,
                             best.pt and metrics.csv after each epoch (so it resumes from that epoch)
    eval/<name>/             the tables of each finished evaluation (episodes.csv, per_seed.csv, ...)

A step whose marker the cell's folder lacks and the ledger holds is restored instead of run: its
files are copied back (and checked against the marker's sha256), and a collected step is
collected again (seeded, driven by the restored checkpoint before it) only where a training still
to run reads its episodes; their content must be the recorded one, or the cell stops with one
line. A finished cell restores in seconds, and a cell stopped inside a training goes on from the
last epoch its ledger holds.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterable
from pathlib import Path

from sumodrive.harness.core.atomic import atomic_write_bytes, atomic_write_text
from sumodrive.harness.core.dataformat import EPISODES_DIR

LEDGER = "ledger"
STEPS = "steps"
FRAMES_CSV = "frames.csv"


def _sha(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def content_sha256(data: Path, names: Iterable[str]) -> str:
    """The content of episodes ``names`` of the dataset ``data``: the sha256 of their sorted names,
    each with the sha256 of its ``frames.csv`` (the frames' labels, poses and actions; the images
    follow from them and the renderer's appearance version, which the dataset's manifest names)."""
    lines = []
    for name in sorted(names):
        frames = Path(data) / EPISODES_DIR / name / FRAMES_CSV
        lines.append(f"{name} {_sha(frames.read_bytes())}\n")
    return _sha("".join(lines).encode())


def round_episodes(data: Path, k: int) -> list[str]:
    """The names of the episodes of round ``k`` the dataset holds as its own (not the links of the
    shared expert collection)."""
    out = []
    folder = Path(data) / EPISODES_DIR
    if not folder.is_dir():
        return out
    for ep in sorted(folder.iterdir()):
        if ep.is_symlink() or not (ep / "episode.json").is_file() or not (ep / FRAMES_CSV).is_file():
            continue
        try:
            if json.loads((ep / "episode.json").read_text()).get("round") == k:
                out.append(ep.name)
        except (OSError, UnicodeDecodeError, ValueError):
            continue  # a damaged episode: collect's own scan deals with it
    return out


class Ledger:
    """The ledger of one cell: ``folder`` is ``<out>/ledger/<cell id>``; paths are relative to it
    and to the cell's folder alike."""

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)

    def path(self, rel: str | Path) -> Path:
        return self.folder / rel

    def marker(self, step: str) -> dict | None:
        path = self.folder / STEPS / f"{step}.json"
        if not path.is_file():
            return None
        try:
            value = json.loads(path.read_text())
        except (OSError, UnicodeDecodeError, ValueError):
            return None  # a damaged marker: the step runs again
        return value if isinstance(value, dict) else None

    def put_marker(self, step: str, marker: dict) -> None:
        atomic_write_text(self.folder / STEPS / f"{step}.json", json.dumps(marker, indent=1, sort_keys=True) + "\n")

    def has(self, rel: str | Path) -> bool:
        return (self.folder / rel).is_file()

    def put(self, rel: str | Path, source: Path) -> None:
        """Keep a copy of ``source`` as ``rel`` (atomically; not written where it holds the same bytes)."""
        data = Path(source).read_bytes()
        target = self.folder / rel
        if target.is_file() and target.stat().st_size == len(data) and target.read_bytes() == data:
            return
        target.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(target, data)

    def get(self, rel: str | Path, target: Path) -> str:
        """Copy ``rel`` back to ``target`` (atomically); the sha256 of its bytes."""
        data = (self.folder / rel).read_bytes()
        target = Path(target)
        target.parent.mkdir(parents=True, exist_ok=True)
        if not (target.is_file() and target.read_bytes() == data):
            atomic_write_bytes(target, data)
        return _sha(data)

    def drop(self, rel: str | Path) -> None:
        (self.folder / rel).unlink(missing_ok=True)

    def files(self, rel: str | Path) -> list[str]:
        """The names of the files of the ledger's folder ``rel``."""
        folder = self.folder / rel
        return sorted(p.name for p in folder.iterdir() if p.is_file()) if folder.is_dir() else []
