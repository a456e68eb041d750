"""Output folders: what a folder holds, and making one ready for a command's output.

Every command that writes a folder (``evaluate``'s run folder, ``collect``'s dataset, ``train``'s,
``pretrain``'s and ``train-masks``' runs, ``report``'s page, ``render``'s images, ``study``'s
folder and its cells' folder) goes through
``prepare_out`` first, so that a wrong ``--out`` is refused in one line before anything is
written. ``--out`` must be missing, empty, or a folder this tool wrote of the same kind (then the
command resumes or rewrites its own files): a path that is a file or cannot be created or
written, a folder of the other kind (a dataset given to ``evaluate``: its ``manifest.json`` would
be overwritten) and a non-empty folder this tool did not write (a ``summary.csv`` the user keeps
there) are refused. ``folder_kind`` recognises the folders of earlier versions too, by the files
they have always written (a run without ``manifest.json`` by its ``episodes.csv``, a training run
killed in its first epoch by its ``tb/`` folder).
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Collection
from pathlib import Path

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.lock import LOCK_NAME

RUN, DATASET = "run", "dataset"
TRAINING, PRETRAINING, REPORT, RENDER = "training", "pretraining", "report", "renders"
STUDY, STUDY_CELLS = "study", "study-cells"
_NAMES = {
    RUN: "an evaluation run (sumodrive evaluate)",
    DATASET: "a dataset (sumodrive collect)",
    TRAINING: "a training run (sumodrive train or train-masks)",
    PRETRAINING: "a pretraining run (sumodrive pretrain)",
    REPORT: "a report (sumodrive report)",
    RENDER: "rendered frames (sumodrive render)",
    STUDY: "a study (sumodrive study)",
    STUDY_CELLS: "a study's cells (sumodrive study)",
}
#: The marker file of each kind recognised by its ``{"kind": ...}`` (``_kind_marker``).
KIND_MARKERS = {REPORT: "report.json", STUDY: "study.json", STUDY_CELLS: "cells.json"}
#: What ``sumodrive render`` writes into its folder.
_RENDER_FILE = re.compile(r"(rgb|seg|depth)_\w+\.png|sheet\.png|scene\.npz|.*\.glb|\..*\.tmp")


def _manifest_kind(path: Path) -> str | None:
    try:
        manifest = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise SumodriveError(f"{path} is damaged ({type(exc).__name__}); repair or delete it, or use another --out") \
            from None  # fmt: skip
    if not isinstance(manifest, dict):
        raise SumodriveError(f"{path} is not a manifest (not a JSON object); repair or delete it, or use another --out")
    if "suite" in manifest and "agent" in manifest:
        return RUN
    if "appearance_version" in manifest and "by_weather" in manifest:
        return DATASET
    return None


def _kind_marker(folder: Path, kind: str) -> bool:
    """``folder`` holds ``KIND_MARKERS[kind]``, a JSON object whose ``kind`` is ``kind``."""
    try:
        return json.loads((folder / KIND_MARKERS[kind]).read_text()).get("kind") == kind
    except (OSError, UnicodeDecodeError, ValueError, AttributeError):
        return False


def _ours_in_passing(name: str) -> bool:
    """A writer's lock, or a temporary file of an atomic write that a kill left behind: no content."""
    return name == LOCK_NAME or (name.startswith(".") and name.endswith(".tmp"))


def folder_kind(folder: Path) -> str | None:
    """Which of this tool's outputs ``folder`` holds (``RUN``, ``DATASET``, ``TRAINING``,
    ``PRETRAINING``, ``REPORT``, ``RENDER``, ``STUDY``, ``STUDY_CELLS``), or ``None`` (missing, empty, or not ours); a
    ``manifest.json`` that is not a JSON object is refused, naming it."""
    folder = Path(folder)
    if not folder.is_dir():
        return None
    if (folder / "manifest.json").is_file():
        return _manifest_kind(folder / "manifest.json")
    if (folder / "pretrain.json").is_file():
        return PRETRAINING
    for kind in KIND_MARKERS:  # report.json, study.json, cells.json
        if _kind_marker(folder, kind):
            return kind
    if any((folder / name).is_file() for name in ("last.pt", "best.pt", "metrics.csv")) \
            or any((folder / "tb").glob("events.out.tfevents.*")):  # fmt: skip
        return TRAINING
    if (folder / "episodes.csv").is_file() or (folder / "simulation_results.json").is_file() \
            or any((folder / "episodes").glob("*.json")):  # a run before manifest.json, or killed  # fmt: skip
        return RUN
    names = [p.name for p in folder.iterdir() if not _ours_in_passing(p.name)]
    episodes = folder / "episodes"
    if names == ["episodes"] and episodes.is_dir() and all(p.is_dir() for p in episodes.iterdir()):
        return DATASET  # a collection killed in its first episode
    if names and ("sheet.png" in names or all(_RENDER_FILE.fullmatch(n) for n in names)):
        return RENDER
    return None


def describe(kind: str) -> str:
    return _NAMES.get(kind, kind)


def check_out(folder: str | os.PathLike, kind: str, flag: str = "--out", foreign_ok: bool = False,
              keep: Collection[str] = ()) -> Path:  # fmt: skip
    """``folder`` as a ``Path`` if it may take output of ``kind`` (one of the kinds above), else a
    one-line ``SumodriveError``: it must be missing, empty or ``kind``'s own (``foreign_ok``: or
    any folder that holds none of this tool's outputs, ``report --force``; ``keep``: names of the
    user's files that may lie in it, a study's spec in the study's own folder). Creates nothing."""
    if not str(folder).strip():
        raise SumodriveError(f"{flag} is an empty string; name a folder, e.g. {flag} results/my_output")
    folder = Path(folder)
    try:
        if folder.exists() and not folder.is_dir():
            raise SumodriveError(f"{flag} {folder} is a file, not a folder; pass a folder path")
        if not folder.exists():
            check_file_out(folder, flag)  # the name's length, the nearest existing folder writable
            return folder
        found = folder_kind(folder)
        if found is not None and found != kind:
            raise SumodriveError(f"{flag} {folder} holds {describe(found)}, not {describe(kind)}; use another {flag}")
        if found is None and not foreign_ok:
            names = sorted(p.name for p in folder.iterdir() if not _ours_in_passing(p.name) and p.name not in keep)
            if names:
                shown = ", ".join(names[:3]) + (", ..." if len(names) > 3 else "")
                raise SumodriveError(f"{flag} {folder} is not empty ({shown}) and holds nothing sumodrive wrote; "
                                     f"pass a new or empty folder, or a folder of {describe(kind)}")  # fmt: skip
    except OSError as exc:
        raise SumodriveError(f"{flag} {folder} cannot be used ({exc.strerror}); {fix_for(exc)}") from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise SumodriveError(f"{flag} {folder} is not writable; pass a writable folder")
    return folder


def prepare_out(folder: str | os.PathLike, kind: str, flag: str = "--out", foreign_ok: bool = False,
                keep: Collection[str] = ()) -> Path:  # fmt: skip
    """``check_out``, then create ``folder`` (and its parents)."""
    folder = check_out(folder, kind, flag, foreign_ok, keep)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SumodriveError(f"{flag} {folder} cannot be created ({exc.strerror}); {fix_for(exc)}") from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise SumodriveError(f"{flag} {folder} is not writable; pass a writable folder")
    return folder


def check_file_out(path: str | os.PathLike, flag: str) -> Path:
    """Refuse, before any work, a file ``path`` that could not be written: a folder, a name too
    long, or a place that cannot be created or written. Creates nothing."""
    if not str(path).strip():
        raise SumodriveError(f"{flag} is an empty string; name a file")
    path = Path(path)
    try:
        if path.is_dir():
            raise SumodriveError(f"{flag} {path} is a folder; give a file name in it")
        parent = path.parent
        while not parent.exists():
            parent = parent.parent
        if not parent.is_dir():
            raise SumodriveError(f"{flag} {path}: {parent} is a file, not a folder; pass another path")
        limit = os.pathconf(parent, "PC_NAME_MAX")
        long = [p for p in path.parts if len(os.fsencode(p)) > limit]
        if long:
            raise SumodriveError(f"{flag} {path}: the name {long[0][:40]}... is longer than {limit} bytes; "
                                 "use a shorter name")  # fmt: skip
        if not os.access(parent, os.W_OK | os.X_OK):
            raise SumodriveError(f"{flag} {path}: {parent} is not writable; pass a writable location")
    except OSError as exc:
        raise SumodriveError(f"{flag} {path} cannot be written ({exc.strerror}); {fix_for(exc)}") from None
    return path


def fix_for(exc: OSError) -> str:
    """What to do about an ``OSError``, by its errno: the second half of its one-line message."""
    import errno

    return {
        errno.ENOSPC: "free disk space (what was written before is kept) and run the same command again",
        errno.EDQUOT: "free disk space within your quota and run the same command again",
        errno.EROFS: "the file system is read-only: pass a path on a writable one",
        errno.EACCES: "pass a path you may write (or read), or change its permissions",
        errno.EPERM: "pass a path you may write (or read), or change its permissions",
        errno.ENAMETOOLONG: "use a shorter name",
        errno.EISDIR: "that is a folder: give a file",
        errno.ENOTDIR: "a part of the path is a file, not a folder: fix the path",
        errno.ELOOP: "the path has a loop of symbolic links: fix the link",
        errno.ENOENT: "check the path",
        errno.EEXIST: "remove it or pass another path",
        errno.EMFILE: "too many open files: raise the limit (ulimit -n) or use fewer --workers",
    }.get(exc.errno, "check the path and the disk, then run the same command again")


def os_error_line(exc: OSError) -> str:
    """The one-line message of an ``OSError``: the path(s), what went wrong, what to do (the CLI's
    ``error:`` line for it, in this process or a worker's)."""
    paths = " -> ".join(str(p) for p in (exc.filename, exc.filename2) if p is not None)
    what = exc.strerror or type(exc).__name__
    if len(paths) > 200:
        paths = paths[:100] + "..." + paths[-60:]
    return f"{paths + ': ' if paths else ''}{what}; {fix_for(exc)}"
